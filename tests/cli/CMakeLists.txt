# End-to-end checks of exorehab-cli: each case is its own CTest test.
set(cli_cases
  unknown_option unknown_subject bad_config_key bad_exercise missing_weights
  simulate_outputs replay_reproduces_simulate mismatched_weights_refused)
foreach(case IN LISTS cli_cases)
  add_test(NAME cli.${case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${case} $<TARGET_FILE:exorehab-cli>
            ${CMAKE_CURRENT_BINARY_DIR}/work-${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli)
endforeach()
