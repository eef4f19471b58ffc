#!/bin/busybox sh
# /init of the VM test's initramfs: loads the kernel's CAN modules, creates vcan0, runs the
# guest test and prints its result marker, then powers off. run_vm_test.sh fills @GUEST_ARGS@.
/bin/busybox --install -s /bin
export PATH=/bin GTEST_COLOR=no
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
echo "EXOREHAB-VM: guest start, kernel $(uname -r), $(nproc) CPU(s)"

result=FAIL
setup_ok=1
for m in can can-raw can-dev vcan sch_plug; do
  insmod "/modules/$m.ko" || { echo "EXOREHAB-VM: insmod $m failed"; setup_ok=0; }
done
ip link add dev vcan0 type vcan || { echo "EXOREHAB-VM: cannot create vcan0"; setup_ok=0; }
ip link set dev vcan0 up || setup_ok=0
ip link show dev vcan0

if [ "$setup_ok" = 1 ]; then
  /guest/test @GUEST_ARGS@
  rc=$?
  echo "EXOREHAB-VM: guest test exited $rc"
  [ "$rc" = 0 ] && result=PASS
else
  dmesg | tail -n 30
fi
echo "EXOREHAB-VM-RESULT: $result"
poweroff -f
