add_executable(exorehab_core_tests
  test_odd_power.cpp
  test_body_segments.cpp
  test_arm_dynamics.cpp
  test_simulator.cpp
  test_exercise.cpp
  test_nn_itsm.cpp
  test_learned_state.cpp
  test_config.cpp
  test_protocol_regression.cpp
)
target_link_libraries(exorehab_core_tests PRIVATE exorehab_config GTest::gtest_main exorehab_warnings)
target_compile_definitions(exorehab_core_tests
  PRIVATE EXOREHAB_RESOURCE_DIR="${EXOREHAB_RESOURCE_DIR}")
gtest_discover_tests(exorehab_core_tests PROPERTIES LABELS core)

# Its own executable: it replaces the global operator new to count allocations.
add_executable(exorehab_no_alloc_tests test_no_allocation.cpp)
target_link_libraries(exorehab_no_alloc_tests PRIVATE exorehab_core GTest::gtest_main exorehab_warnings)
gtest_discover_tests(exorehab_no_alloc_tests PROPERTIES LABELS core)
