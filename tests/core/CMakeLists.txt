add_executable(exorehab_core_tests
  test_odd_power.cpp
  test_body_segments.cpp
  test_arm_dynamics.cpp
  test_simulator.cpp
  test_exercise.cpp
  test_exercise_ramp_in.cpp
  test_exercise_issues.cpp
  test_nn_itsm.cpp
  test_learned_state.cpp
  test_config.cpp
  test_subject_file.cpp
  test_subject_impedance.cpp
  test_assessment_protocol.cpp
  test_event_clock.cpp
)
target_link_libraries(exorehab_core_tests PRIVATE exorehab_config GTest::gtest_main exorehab_warnings)
target_compile_definitions(exorehab_core_tests
  PRIVATE EXOREHAB_RESOURCE_DIR="${EXOREHAB_RESOURCE_DIR}")
gtest_discover_tests(exorehab_core_tests PROPERTIES LABELS core)

# Its own executable: it links the allocation counter (tests/support).
add_executable(exorehab_no_alloc_tests test_no_allocation.cpp)
target_link_libraries(exorehab_no_alloc_tests PRIVATE exorehab_core exorehab_alloc_counter GTest::gtest_main
  exorehab_warnings)
gtest_discover_tests(exorehab_no_alloc_tests PROPERTIES LABELS core)

# The session runtime on the simulated backend (links hal for SimulatedExo).
add_executable(exorehab_runtime_tests
  runtime/test_session_trajectory.cpp
  runtime/test_approach.cpp
  runtime/test_control_timing.cpp
  runtime/test_session_timing.cpp
  runtime/test_session_approach.cpp
  runtime/test_session_hold.cpp
  runtime/test_session_estop.cpp
  runtime/test_safety_supervisor.cpp
  runtime/test_session_loop.cpp
  runtime/test_session_window.cpp
  runtime/test_memory_lock.cpp
)
target_link_libraries(exorehab_runtime_tests PRIVATE exorehab_hal exorehab_config GTest::gtest_main exorehab_warnings)
target_compile_definitions(exorehab_runtime_tests PRIVATE EXOREHAB_RESOURCE_DIR="${EXOREHAB_RESOURCE_DIR}")
gtest_discover_tests(exorehab_runtime_tests PROPERTIES LABELS runtime)

add_executable(exorehab_runtime_alloc_tests runtime/test_runtime_no_allocation.cpp)
target_link_libraries(exorehab_runtime_alloc_tests PRIVATE exorehab_hal exorehab_alloc_counter
  GTest::gtest_main exorehab_warnings)
gtest_discover_tests(exorehab_runtime_alloc_tests PROPERTIES LABELS runtime)

# The seed-001 controllers (issue 3): regressors, control laws, gain conditions, the
# paper's simulation study and the seed-000 protocol with the shipped gains.
add_executable(exorehab_seed001_tests
  test_regressors.cpp
  test_seed001_controllers.cpp
  test_gain_conditions.cpp
  test_seed001_config.cpp
)
target_link_libraries(exorehab_seed001_tests PRIVATE exorehab_config GTest::gtest_main exorehab_warnings)
target_compile_definitions(exorehab_seed001_tests
  PRIVATE EXOREHAB_RESOURCE_DIR="${EXOREHAB_RESOURCE_DIR}")
gtest_discover_tests(exorehab_seed001_tests PROPERTIES LABELS core)

add_executable(exorehab_seed001_no_alloc_tests test_seed001_no_allocation.cpp)
target_link_libraries(exorehab_seed001_no_alloc_tests PRIVATE exorehab_config exorehab_alloc_counter
  GTest::gtest_main exorehab_warnings)
gtest_discover_tests(exorehab_seed001_no_alloc_tests PROPERTIES LABELS core)

add_executable(exorehab_assessment_no_alloc_tests test_assessment_no_allocation.cpp)
target_link_libraries(exorehab_assessment_no_alloc_tests PRIVATE exorehab_config
  exorehab_alloc_counter GTest::gtest_main exorehab_warnings)
gtest_discover_tests(exorehab_assessment_no_alloc_tests PROPERTIES LABELS core)
