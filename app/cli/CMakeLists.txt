add_library(exorehab_cli_commands STATIC
  run_options.cpp
  weights_file.cpp
  simulate_command.cpp
  replay_command.cpp
  demo_command.cpp
  check_gains_command.cpp
  run_command.cpp
  timing_baseline_command.cpp
  drive_emulator_command.cpp
  assess_command.cpp
)
target_include_directories(exorehab_cli_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_cli_commands
  PUBLIC exorehab_services exorehab_estimate exorehab_config exorehab_hal CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE exorehab_warnings)

# The database commands.
target_sources(exorehab_cli_commands PRIVATE
  db_cli.cpp
  db_command.cpp
  rescue_lines.cpp
  subject_command.cpp
  exercise_command.cpp
  session_command.cpp
  session_run_command.cpp
  session_assess_command.cpp
  impedance_print.cpp
)
target_link_libraries(exorehab_cli_commands PUBLIC exorehab_db exorehab_impedance)

# Who acts: --user and the password (db_cli.cpp), the accounts and the audit trail.
target_sources(exorehab_cli_commands PRIVATE
  password_input.cpp
  user_command.cpp
  audit_command.cpp
  device_command.cpp
  station_command.cpp
)
target_link_libraries(exorehab_cli_commands PUBLIC exorehab_accounts exorehab_records)

add_executable(exorehab-cli main.cpp)
target_link_libraries(exorehab-cli PRIVATE exorehab_cli_commands exorehab_version exorehab_warnings)

# The PDF reports: the report layer of ui/ (Qt Gui, QPdfWriter); the other commands stay Qt-free.
target_sources(exorehab_cli_commands PRIVATE report_command.cpp)
target_link_libraries(exorehab_cli_commands PUBLIC exorehab_ui_report)
