#!/usr/bin/env bash
# check-deb-clean.sh PACKAGE.deb: installs the package with apt on a clean Debian 12 (a
# debootstrap minbase chroot of bookworm, from the network) and runs it there: exorehab
# --help, the GUI for 5 s offscreen, exorehab-cli demo, a recorded session (its snapshot must
# name /usr/share/exorehab/config/default.yaml) and its PDF report. Needs root, debootstrap
# and a Debian mirror (MIRROR, default deb.debian.org); takes a few minutes.
set -euo pipefail
deb=$(realpath "$1")
mirror=${MIRROR:-http://deb.debian.org/debian}
[ "$(id -u)" -eq 0 ] || { echo "check-deb-clean.sh: run it as root (chroot)"; exit 2; }
command -v debootstrap >/dev/null || { echo "check-deb-clean.sh: apt install debootstrap"; exit 2; }
root=$(mktemp -d "${TMPDIR:-/tmp}/exorehab-clean.XXXXXX")
cleanup() {
    umount "$root/proc" 2>/dev/null || true
    rm -rf "$root"
}
trap cleanup EXIT
echo "debootstrap bookworm (minbase) into $root"
debootstrap --variant=minbase bookworm "$root" "$mirror" >"$root.debootstrap.log" 2>&1 ||
    { tail -20 "$root.debootstrap.log"; exit 1; }
rm -f "$root.debootstrap.log"
cp "$deb" "$root/tmp/"
mount -t proc proc "$root/proc"
in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/bin:/bin HOME=/root LANG=C.UTF-8 "$@"; }
in_root /bin/bash -c "export DEBIAN_FRONTEND=noninteractive; apt-get update -qq &&
    apt-get install -y -qq ./tmp/$(basename "$deb")" >"$root/tmp/apt.log" 2>&1 ||
    { tail -20 "$root/tmp/apt.log"; exit 1; }
echo "apt install: $(grep -c '^Setting up' "$root/tmp/apt.log") packages set up"
in_root /bin/bash -c 'set -e; cd /tmp
    exorehab --help >/dev/null
    QT_QPA_PLATFORM=offscreen timeout 5 exorehab 2>/dev/null || [ $? -eq 124 ]
    exorehab-cli demo | grep "s2, reusing weights"
    exorehab-cli subject add --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88
    exorehab-cli session run --subject S2 --exercise paper --duration 2 | head -n 1
    exorehab-cli session export --id 1 --json s.json
    grep -q "config_file: /usr/share/exorehab/config/default.yaml" s.json
    exorehab-cli report --session 1 --pdf report.pdf 2>/dev/null'
echo "PASS: $(basename "$deb") installs and runs on a clean Debian 12"
