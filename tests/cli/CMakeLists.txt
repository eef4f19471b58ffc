# End-to-end checks of exorehab-cli: each case is its own CTest test.
set(cli_cases
  version unknown_option unknown_subject bad_config_key bad_exercise missing_weights
  simulate_outputs replay_reproduces_simulate replay_adds_the_hold mismatched_weights_refused
  seed001_payload_arm_csv seed001_bad_options check_gains)
foreach(case IN LISTS cli_cases)
  add_test(NAME cli.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${case} $<TARGET_FILE:exorehab-cli>
            ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli)
endforeach()

# The database commands (db/, issue 6).
set(db_cli_cases
  db_subjects_exercises db_foreign_file_refused db_session_export db_weight_reuse
  db_weights_unfinished db_crash_sigkill db_removed_mid_session db_import_rescue_bad_input db_report
  db_compact db_backup)
foreach(case IN LISTS db_cli_cases)
  add_test(NAME cli.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/db_cli_test.sh ${case} $<TARGET_FILE:exorehab-cli>
            ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS "cli;db")
endforeach()

# The database commands on a PostgreSQL server of the test's own (issue 28); exit 77: no
# server programs, skipped.
foreach(case IN ITEMS db_server_subjects_sessions db_server_assess_rescue_compact
    db_server_bad_uris db_server_dump_restore db_server_two_stations db_server_lost_mid_session
    db_server_copy)
  add_test(NAME cli.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/db_server_cli_test.sh ${case}
            $<TARGET_FILE:exorehab-cli> ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS "cli;db;server" SKIP_RETURN_CODE 77)
endforeach()

# `run` and `timing-baseline` (the session runtime).
foreach(case IN ITEMS run_completes run_estop run_nan run_bad_injection timing_baseline
    run_rom_options run_ramp_in run_stall run_stall_refusals run_approach
    station_check_json station_check_stall station_check_bad_input station_check_can_emulated
    device_home_emulated)
  add_test(NAME cli.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_run_test.sh ${case} $<TARGET_FILE:exorehab-cli>
            ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli)
endforeach()

# The CAN backends (hal/, issue 4).
foreach(case IN ITEMS can_backend_without_kernel_support can_emulated_session)
  add_test(NAME cli.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${case} $<TARGET_FILE:exorehab-cli>
            ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS "cli;hal")
endforeach()

# Accounts, --user and the audit trail (issue 20).
foreach(case IN ITEMS accounts_users accounts_audit_tamper accounts_no_secrets)
  add_test(NAME cli.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/accounts_cli_test.sh ${case}
            $<TARGET_FILE:exorehab-cli> ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS "cli;db")
endforeach()

# `assess`: the passive stretch assessment on a simulated subject (issue 21).
foreach(case IN ITEMS assess_subject_file assess_bad_subject_file assess_bad_options)
  add_test(NAME cli.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_assess_test.sh ${case} $<TARGET_FILE:exorehab-cli>
            ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli)
endforeach()

# `session assess` and `session estimate` (issue 21); the fit `session run` prints.
foreach(case IN ITEMS session_assess session_estimate_short session_run_prints_fit)
  add_test(NAME cli.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/impedance_cli_test.sh ${case} $<TARGET_FILE:exorehab-cli>
            ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS "cli;db")
endforeach()
