add_library(exorehab_cli_commands STATIC
  run_options.cpp
  summary_json.cpp
  weights_file.cpp
  simulate_command.cpp
  replay_command.cpp
  demo_command.cpp
)
target_include_directories(exorehab_cli_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_cli_commands
  PUBLIC exorehab_config CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE exorehab_warnings)
target_compile_definitions(exorehab_cli_commands
  PRIVATE EXOREHAB_DEFAULT_CONFIG="${EXOREHAB_RESOURCE_DIR}/config/default.yaml")

add_executable(exorehab-cli main.cpp)
target_link_libraries(exorehab-cli PRIVATE exorehab_cli_commands exorehab_warnings)
