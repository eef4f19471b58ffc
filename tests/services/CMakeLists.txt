# The application services (app/services): every session through the supervised loop.
add_executable(exorehab_services_tests
  test_protocol_regression.cpp
  test_seed001_protocol.cpp
  test_payload_study.cpp
  test_backend_tracking.cpp
  test_session_service.cpp
  test_session_export.cpp
  test_run_choices.cpp
  test_database_moved_session.cpp
  test_session_approach.cpp
  test_telemetry_layout_sessions.cpp
  test_config_file.cpp
  test_exercise_phases.cpp
  test_impedance_trend.cpp
  test_session_impedance.cpp
  test_impedance_estimate.cpp
  test_assessment_run.cpp
  test_session_stops.cpp
  test_one_clock.cpp
  test_derived_clock.cpp
  test_end_feel_assessment.cpp
  test_commissioning.cpp
  test_station_check.cpp
  test_session_recording.cpp
  test_recording_feed.cpp
)
target_link_libraries(exorehab_services_tests PRIVATE exorehab_services exorehab_estimate
  exorehab_report_data exorehab_impedance GTest::gtest_main
  exorehab_warnings)
target_compile_definitions(exorehab_services_tests
  PRIVATE EXOREHAB_RESOURCE_DIR="${EXOREHAB_RESOURCE_DIR}")
# test_config_file: the defaults' file is the build tree's copy.
add_dependencies(exorehab_services_tests exorehab_build_tree_resources)
gtest_discover_tests(exorehab_services_tests PROPERTIES LABELS services DISCOVERY_TIMEOUT 60)

# Accounts, roles and the audit trail through the shared services (issue 20).
add_executable(exorehab_accounts_tests
  test_accounts.cpp
  test_audited_day.cpp
)
target_link_libraries(exorehab_accounts_tests PRIVATE exorehab_records exorehab_services
  GTest::gtest_main exorehab_warnings)
gtest_discover_tests(exorehab_accounts_tests PROPERTIES LABELS services DISCOVERY_TIMEOUT 60)

# A clinic server lost mid-session (issue 28 item 5), on the tests' own PostgreSQL server.
add_executable(exorehab_server_loss_tests test_server_loss.cpp)
target_link_libraries(exorehab_server_loss_tests PRIVATE exorehab_records exorehab_services
  exorehab_pg_test_server GTest::gtest_main exorehab_warnings)
gtest_discover_tests(exorehab_server_loss_tests PROPERTIES LABELS server DISCOVERY_TIMEOUT 60)
