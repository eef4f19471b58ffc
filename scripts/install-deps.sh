#!/usr/bin/env bash
# Installs the Debian 12 packages ExoRehab builds with. Uses sudo when not root.
set -euo pipefail
packages=(
  build-essential cmake
  libeigen3-dev libfmt-dev libspdlog-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libboost-dev
  libsqlite3-dev zlib1g-dev  # db/: the session database
  libzstd-dev  # db/: telemetry chunk layout 3 (zstd; zlib still reads layouts 1 and 2)
  libpq-dev  # db/: the PostgreSQL engine (libpq, the C client) for a postgresql:// --db
  postgresql  # tests: the server tests start a PostgreSQL 15 of their own (initdb, pg_ctl)
  libsodium-dev  # db/, services/accounts: SHA-256 of the audit chain, Argon2id passwords
  sqlite3  # tests/cli: the audit tampering tests edit the file with the sqlite3 shell
  libgtest-dev libbenchmark-dev
  qt6-base-dev qt6-tools-dev qt6-l10n-tools  # ui/, app/gui: Widgets, Test, linguist tools
  qt6-translations-l10n  # Qt's own French (file dialog, standard buttons); a ui test checks it
  fonts-dejavu-core  # text on the offscreen platform (fontconfig)
  xvfb xauth imagemagick poppler-utils  # screenshots (xvfb-run, import), PDF checks
  clang-format-14  # the formatting test
  dpkg-dev file  # cpack -G DEB: dpkg-shlibdeps computes the package's Depends (tests/install)
  desktop-file-utils  # tests/install: desktop-file-validate on the menu entry
  qemu-system-x86 linux-image-amd64 busybox-static cpio  # tests/vm: SocketCAN on a real kernel
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi
echo "Installing: ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
