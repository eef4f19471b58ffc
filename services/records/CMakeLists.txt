# The audited edits and exports: each checks the actor's permission, does the action and
# appends its audit row in the same transaction. The CLI and the GUI both go through them.
add_library(exorehab_records STATIC
  change_set.cpp
  subject_records.cpp
  exercise_records.cpp
  session_records.cpp
  pending_rescues.cpp
  device_records.cpp
)
target_include_directories(exorehab_records PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_records
  PUBLIC exorehab_accounts exorehab_services exorehab_db nlohmann_json::nlohmann_json
  PRIVATE exorehab_warnings fmt::fmt)
