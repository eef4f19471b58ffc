find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
# zstd: telemetry chunk layout 3 (Debian's libzstd-dev ships libzstd.pc).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
# libsodium: SHA-256 of the audit chain (and Argon2id in services/accounts).
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
# libpq (PostgreSQL's C client, Debian's libpq-dev): the server engine, pg_engine.cpp.
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)

# SQLite or PostgreSQL persistence and the session recorder (a non-real-time thread). No Qt.
add_library(exorehab_db STATIC
  connection.cpp
  statement.cpp
  sqlite_engine.cpp
  pg_engine.cpp
  pg_placeholders.cpp
  pg_schema.cpp
  pg_station_role.cpp
  migrations.cpp
  commissioning_repository.cpp
  station_check_repository.cpp
  station_name.cpp
  station_witness.cpp
  database.cpp
  subject_repository.cpp
  exercise_repository.cpp
  exercise_snapshot.cpp
  session_repository.cpp
  session_locks.cpp
  end_cause_columns.cpp
  telemetry_chunk_codec.cpp
  telemetry_chunk_v3.cpp
  telemetry_column_coding.cpp
  telemetry_compaction.cpp
  telemetry_log.cpp
  weights_repository.cpp
  weights_choice.cpp
  session_recorder.cpp
  rescue_file.cpp
  rescue_import.cpp
  migration_accounts.cpp
  migration_records.cpp
  migration_end_feel.cpp
  migration_stations.cpp
  migration_change_notices.cpp
  change_notice.cpp
  pg_change_listener.cpp
  assessment_segments.cpp
  account_repository.cpp
  audit_log.cpp
  audit_witness.cpp
  utc_time.cpp
  database_backup.cpp
  database_copy.cpp
  integrity_check.cpp
  session_audit.cpp
  impedance_schema.cpp
  impedance_repository.cpp
  impedance_reason_schema.cpp
)
target_include_directories(exorehab_db PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(exorehab_db
  PUBLIC exorehab_config SQLite::SQLite3 Threads::Threads
  PRIVATE PkgConfig::LIBPQ ZLIB::ZLIB PkgConfig::ZSTD PkgConfig::SODIUM nlohmann_json::nlohmann_json exorehab_warnings)
