# The Qt-free application services the CLI and the GUI share: resolving a run, the
# hardware behind it, running a (recorded) session through the supervised loop.
add_library(exorehab_services STATIC
  run_request.cpp
  run_trajectory.cpp
  assessment_session.cpp
  stored_run.cpp
  session_backend.cpp
  session_consumers.cpp
  session_export.cpp
  session_json.cpp
  session_service.cpp
  session_recording.cpp
  recording_feed.cpp
  session_ending.cpp
  config_snapshot.cpp
  config_file.cpp
  resource_paths.cpp
  live_feed.cpp
  event_lines.cpp
  impedance_not_estimated.cpp
)
target_include_directories(exorehab_services PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(exorehab_services
  PUBLIC exorehab_config exorehab_hal exorehab_db nlohmann_json::nlohmann_json
  PRIVATE exorehab_warnings)
