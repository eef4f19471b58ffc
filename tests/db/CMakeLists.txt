add_executable(exorehab_db_tests
  test_migrations.cpp
  test_repositories.cpp
  test_telemetry_chunk_codec.cpp
  test_telemetry_chunk_v3.cpp
  test_telemetry_compaction.cpp
  test_session_recorder.cpp
  test_database_backup.cpp
  test_file_permissions.cpp
  test_database_moved.cpp
  test_validation_issues.cpp
  test_audit_log.cpp
  test_audit_witness.cpp
  test_impedance_repository.cpp
  test_migration_impedance.cpp
  test_migration_reason.cpp
  test_engines.cpp
  test_audit_stations.cpp
  test_session_locks.cpp
  test_change_listener.cpp
  test_database_copy.cpp
  test_rescue_on_server.cpp
)
target_link_libraries(exorehab_db_tests PRIVATE exorehab_db exorehab_pg_test_server
  GTest::gtest_main exorehab_warnings)
# Every test here is `db`; the instances on the tests' own PostgreSQL server
# (engine_fixture.h) are `server` too. (A list given through gtest_discover_tests'
# PROPERTIES loses its ';' in CMake 3.25, hence the directory's label.)
set_property(DIRECTORY PROPERTY LABELS db)
gtest_discover_tests(exorehab_db_tests TEST_FILTER "-*/Postgres:*OnServer.*" PROPERTIES LABELS db)
gtest_discover_tests(exorehab_db_tests TEST_FILTER "*/Postgres:*OnServer.*" PROPERTIES LABELS server)
