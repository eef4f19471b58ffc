# Commissioning (issue 26): in exorehab_services, whose session service runs it for --home.
target_sources(exorehab_services PRIVATE commissioning.cpp device_homing.cpp emulated_bench.cpp)
