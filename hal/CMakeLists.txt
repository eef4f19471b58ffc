# Hardware abstraction: the ExoHardware interface and its backends. No Qt.
add_library(exorehab_hal STATIC
  simulated_exo.cpp
  clock/monotonic_clock.cpp
  can/socket_can_bus.cpp
  can/virtual_can_bus.cpp
  can/virtual_can_wire.cpp
  can/can_bit_timing.cpp
  can/candump_log.cpp
  can/interface_lock.cpp
  canopen/pdo_mapping.cpp
  canopen/sdo_protocol.cpp
  canopen/sdo_client.cpp
  canopen/sdo_server.cpp
  canopen/bus_budget.cpp
  canopen/emcy.cpp
  canopen/other_master.cpp
  cia402/cia402_state.cpp
  cia402/cia402_driver.cpp
  cia402/cia402_device.cpp
  epos2/drive_config.cpp
  epos2/epos2_setup.cpp
  epos2/homing_setup.cpp
  epos2/epos2_object_dictionary.cpp
  epos2/epos2_device_objects.cpp
  epos2/epos2_homing.cpp
  epos2/emulated_plant.cpp
  epos2/epos2_emulator.cpp
  epos2/epos2_emulator_pdo.cpp
  epos2/epos2_emulator_drive.cpp
  epos2/emulated_drives.cpp
  epos2/emulator_log.cpp
  epos2/socket_can_drives.cpp
  can_exo.cpp
  can_exo_cycle.cpp
  hardware_backend.cpp
)
target_link_libraries(exorehab_hal PUBLIC exorehab_core PRIVATE exorehab_config exorehab_warnings)
