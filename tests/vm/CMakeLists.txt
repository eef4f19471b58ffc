# SocketCAN end to end on the real Linux CAN stack inside a QEMU VM (vm), skipped where
# QEMU or a kernel image is missing. The guest also gets exorehab-cli (build it first):
# the drive emulator and a session as two processes (guest_master_loss_test.cpp). The unit tests of SocketCanBus are in tests/hal.

# Runs inside the VM on vcan0 (needs root there: it takes the link down, adds a qdisc).
add_executable(exorehab_vm_guest_tests
  guest_socket_can_test.cpp
  guest_session_test.cpp
  guest_no_allocation_test.cpp
  guest_master_loss_test.cpp
  guest_one_master_test.cpp
  vcan_control.cpp
)
target_link_libraries(exorehab_vm_guest_tests PRIVATE exorehab_hal exorehab_alloc_counter GTest::gtest_main
  exorehab_warnings)

add_test(NAME vm.socketcan_on_real_kernel
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_vm_test.sh $<TARGET_FILE:exorehab_vm_guest_tests>
          ${CMAKE_CURRENT_BINARY_DIR}/vm-log --with $<TARGET_FILE:exorehab-cli>)
# The process tests home their bench's drives first (a `run --home`, about 20 s on the emulated
# CPU, once per drive emulator): the guest's timeout (run_vm_test.sh) is 420 s. Alone: the guest's
# one emulated CPU keeps its 4 ms sessions only with a host core of its own (next to `ctest -j2`'s
# other tests a session missed 99 % of its deadlines).
set_tests_properties(vm.socketcan_on_real_kernel PROPERTIES LABELS vm SKIP_RETURN_CODE 77 TIMEOUT 480
  RUN_SERIAL TRUE)
