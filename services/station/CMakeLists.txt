# The station check before the patient (issue 27): in exorehab_services, for the CLI's
# `station check` and the GUI's Device page alike.
target_sources(exorehab_services PRIVATE station_check.cpp station_findings.cpp
  can_station_check.cpp station_check_record.cpp)
