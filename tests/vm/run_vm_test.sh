#!/usr/bin/env bash
# Runs a guest test binary on the real Linux CAN stack: boots the installed Debian kernel
# under QEMU (software emulation, no KVM), loads its CAN modules, creates vcan0 and runs
# the binary there. Exit 0: the guest test passed; 1: it failed (guest log kept in LOGDIR);
# 77: skipped, QEMU or a kernel image with CAN modules is missing (CTest SKIP_RETURN_CODE).
#
# usage: run_vm_test.sh BINARY LOGDIR [--with PROGRAM]... [-- GUEST_ARGS...]
#        (each PROGRAM goes to /guest/NAME in the guest, with its shared libraries)
# env:   EXOREHAB_VM_TIMEOUT (s, default 420), EXOREHAB_VM_KERNEL (a /boot/vmlinuz-* path)
set -euo pipefail

skip() { echo "SKIPPED: $*" >&2; exit 77; }
fail() { echo "FAILED: $*" >&2; exit 1; }

[ $# -ge 2 ] || fail "usage: $0 BINARY LOGDIR [--with PROGRAM]... [-- GUEST_ARGS...]"
binary="$(realpath "$1")"
logdir="$2"
shift 2
programs=()
while [ "${1:-}" = "--with" ]; do
  [ -x "${2:-}" ] || fail "--with '${2:-}': the program is missing or not executable (build it first)"
  programs+=("$(realpath "$2")")
  shift 2
done
[ "${1:-}" = "--" ] && shift
guest_args="$*"
timeout_s="${EXOREHAB_VM_TIMEOUT:-420}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

[ -x "$binary" ] || fail "guest test binary '$binary' is missing or not executable"
command -v qemu-system-x86_64 >/dev/null ||
  skip "qemu-system-x86_64 not found (apt-get install qemu-system-x86, or scripts/install-deps.sh)"
command -v cpio >/dev/null || skip "cpio not found (apt-get install cpio)"
busybox=/bin/busybox
[ -x "$busybox" ] && [[ "$(ldd "$busybox" 2>&1 || true)" == *"not a dynamic executable"* ]] ||
  skip "static busybox not found at $busybox (apt-get install busybox-static)"

# The kernel: the newest /boot/vmlinuz-* whose modules include the CAN stack.
kernel="${EXOREHAB_VM_KERNEL:-}"
if [ -z "$kernel" ]; then
  for candidate in $(ls -1 /boot/vmlinuz-* 2>/dev/null | sort -V -r); do
    version="${candidate#/boot/vmlinuz-}"
    if ls "/lib/modules/$version/kernel/drivers/net/can/vcan.ko"* >/dev/null 2>&1; then
      kernel="$candidate"
      break
    fi
  done
fi
[ -n "$kernel" ] || skip "no /boot/vmlinuz-* with CAN modules under /lib/modules (apt-get install linux-image-amd64)"
[ -r "$kernel" ] || skip "kernel image $kernel is not readable by $(id -un)"
version="${kernel#/boot/vmlinuz-}"
moddir="/lib/modules/$version/kernel"

mkdir -p "$logdir"
log="$logdir/guest.log"
work="$(mktemp -d "${TMPDIR:-/tmp}/exorehab-vm.XXXXXX")"
trap 'rm -rf "$work"' EXIT
root="$work/root"
mkdir -p "$root"/{bin,dev,proc,sys,tmp,modules,guest}

# Busybox and its applets (the guest creates the links itself).
cp "$busybox" "$root/bin/busybox"

# The CAN modules, in load order, decompressed so that busybox insmod can load them.
modules=(net/can/can net/can/can-raw drivers/net/can/dev/can-dev drivers/net/can/vcan
         net/sched/sch_plug)
for m in "${modules[@]}"; do
  src="$(ls "$moddir/$m.ko"* 2>/dev/null | head -n1 || true)"
  [ -n "$src" ] || fail "kernel $version has no module $m (looked in $moddir)"
  dst="$root/modules/$(basename "$m").ko"
  case "$src" in
    *.ko.xz) xz -dc "$src" >"$dst" ;;
    *.ko.zst) zstd -qdc "$src" >"$dst" ;;
    *.ko.gz) gzip -dc "$src" >"$dst" ;;
    *.ko) cp "$src" "$dst" ;;
    *) fail "unknown module format: $src" ;;
  esac
done

# The test binary, the programs it runs, and the shared libraries they need, at their
# host paths.
cp "$binary" "$root/guest/test"
for program in "${programs[@]}"; do cp "$program" "$root/guest/$(basename "$program")"; done
for exe in "$binary" "${programs[@]}"; do
  ldd "$exe" | grep -o '/[^ ]*' | while read -r lib; do
    mkdir -p "$root$(dirname "$lib")"
    cp -L "$lib" "$root$lib"
  done
done

sed "s|@GUEST_ARGS@|$guest_args|" "$here/guest_init.sh" >"$root/init"
chmod +x "$root/init"
(cd "$root" && find . -print0 | cpio --null -o -H newc --quiet | gzip -1 >"$work/initramfs.gz")

echo "VM: kernel $kernel, initramfs $(du -h "$work/initramfs.gz" | cut -f1), timeout ${timeout_s}s"
start_ms=$(date +%s%3N)
set +e
timeout --kill-after=5 "$timeout_s" qemu-system-x86_64 -machine q35 -accel tcg -smp "${EXOREHAB_VM_CPUS:-1}" \
  -m 512 -nic none -nographic -no-reboot -kernel "$kernel" -initrd "$work/initramfs.gz" \
  -append "console=ttyS0 panic=-1 quiet" </dev/null >"$log" 2>&1
qemu_rc=$?
set -e
elapsed_ms=$(($(date +%s%3N) - start_ms))
tr -d '\r' <"$log" >"$log.tmp" && mv "$log.tmp" "$log"

# The guest's own output, between its markers, is the report.
sed -n '/EXOREHAB-VM: guest start/,/^EXOREHAB-VM-RESULT/p' "$log" | sed 's/^.*\(EXOREHAB-VM: guest start\)/\1/'
printf 'VM: qemu exited %d after %d.%03d s (boot, test, power-off)\n' "$qemu_rc" \
  $((elapsed_ms / 1000)) $((elapsed_ms % 1000))
[ "$qemu_rc" -ne 124 ] && [ "$qemu_rc" -ne 137 ] || fail "the VM did not power off within ${timeout_s}s; guest log: $log"
grep -q '^EXOREHAB-VM-RESULT: PASS' "$log" || {
  tail -n 60 "$log" >&2
  fail "the guest test did not pass; guest log: $log"
}
echo "PASSED: guest test on the real CAN stack of kernel $version"
