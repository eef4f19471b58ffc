add_executable(exorehab_hal_tests
  test_virtual_can_bus.cpp
  test_pdo_sdo_encoding.cpp
  test_cia402.cpp
  test_can_exo.cpp
  test_can_exo_faults.cpp
  test_candump_log.cpp
  test_drive_config.cpp
  test_hardware_contract.cpp
  test_can_exo_clock.cpp
  test_can_counters.cpp
  test_master_heartbeat.cpp
  test_emulator_log.cpp
  test_interface_lock.cpp
  test_other_master.cpp
  test_bus_budget.cpp
  test_can_exo_stops.cpp
  test_can_exo_homing.cpp
  test_can_bit_timing.cpp
  test_virtual_can_timing.cpp
  test_epos2_encoder.cpp
  test_epos2_pdo.cpp
  test_epos2_digital_io.cpp
  test_epos2_brake.cpp
  test_epos2_homing.cpp
  test_epos2_power_cycle.cpp
  test_epos2_objects.cpp
  test_can_cycle_timing.cpp
)
target_link_libraries(exorehab_hal_tests PRIVATE exorehab_hal exorehab_config GTest::gtest_main exorehab_warnings)
target_compile_definitions(exorehab_hal_tests
  PRIVATE EXOREHAB_RESOURCE_DIR="${EXOREHAB_RESOURCE_DIR}")
gtest_discover_tests(exorehab_hal_tests PROPERTIES LABELS hal)

# Its own executable: it replaces the global operator new to count allocations.
add_executable(exorehab_hal_no_alloc_tests test_hal_no_allocation.cpp)
target_link_libraries(exorehab_hal_no_alloc_tests PRIVATE exorehab_hal exorehab_alloc_counter
  GTest::gtest_main exorehab_warnings)
gtest_discover_tests(exorehab_hal_no_alloc_tests PROPERTIES LABELS hal)

# SocketCanBus on the build machine: the clear errors here, live-interface tests skipped
# without kernel CAN (they run in the VM test, tests/vm).
add_executable(exorehab_socket_can_tests test_socket_can_bus.cpp)
target_link_libraries(exorehab_socket_can_tests PRIVATE exorehab_hal GTest::gtest_main exorehab_warnings)
gtest_discover_tests(exorehab_socket_can_tests PROPERTIES LABELS hal)
