#!/usr/bin/env bash
# install_test.sh CASE CMAKE CPACK BUILD SOURCE: the installed application, away from the
# source and build trees (in a fresh temporary folder, kept when the test fails).
#   destdir: `cmake --install --prefix /usr` into DESTDIR, then run from there.
#   deb:     `cpack -G DEB`, check the package's Depends and contents, unpack it with dpkg -x
#            and run from there.
# Either way the programs run with a clean environment (PATH of the system only, HOME and
# XDG_DATA_HOME in the work folder, cwd elsewhere), and a recorded session's snapshot must
# hold the installed default.yaml: its path under the installed root, and its text (a line
# added to the installed copy only).
set -uo pipefail
case_name=$1
cmake=$2
cpack=$3
build=$(cd "$4" && pwd)
source=$(cd "$5" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/exorehab-install-$case_name.XXXXXX") || exit 1

fail() {
    echo "FAIL: $* (kept: $work)"
    exit 1
}

root=$work/root
case $case_name in
destdir)
    DESTDIR=$root "$cmake" --install "$build" --prefix /usr >"$work/install.log" 2>&1 ||
        fail "cmake --install: $(cat "$work/install.log")"
    ;;
deb)
    (cd "$work" && "$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$work/pkg") \
        >"$work/cpack.log" 2>&1 || fail "cpack: $(cat "$work/cpack.log")"
    deb=$(ls "$work"/pkg/exorehab_*.deb 2>/dev/null | head -n 1)
    [ -n "$deb" ] || fail "no exorehab_*.deb in $work/pkg: $(cat "$work/cpack.log")"
    dpkg-deb -I "$deb" >"$work/info.txt" || fail "dpkg-deb -I $deb"
    grep -q "^ Package: exorehab$" "$work/info.txt" || fail "package name: $(cat "$work/info.txt")"
    grep -q "^ Section: science$" "$work/info.txt" || fail "no section: $(cat "$work/info.txt")"
    grep -q "^ Maintainer: ExoRehab " "$work/info.txt" || fail "the Maintainer does not name the project: $(grep Maintainer "$work/info.txt")"
    # shlibdeps: the libraries the executables link, with versions, not a hand-written list.
    depends=$(sed -n 's/^ Depends: //p' "$work/info.txt")
    tr ',' '\n' <<<"$depends" | sed 's/^ *//; s/ .*//' >"$work/depends.txt"
    for lib in libc6 libstdc++6 libqt6widgets6 libqt6gui6 libqt6core6 libsqlite3-0 \
        libyaml-cpp0.7 libzstd1 libsodium23; do
        grep -qxF "$lib" "$work/depends.txt" || fail "Depends lacks $lib: $depends"
    done
    # Qt's own French (file dialog, standard buttons): apt installs Recommends by default.
    grep -q "^ Recommends: .*qt6-translations-l10n" "$work/info.txt" ||
        fail "Recommends lacks qt6-translations-l10n: $(cat "$work/info.txt")"
    dpkg-deb -c "$deb" >"$work/contents.txt" || fail "dpkg-deb -c $deb"
    dpkg -x "$deb" "$root" || fail "dpkg -x $deb"
    ;;
*)
    fail "unknown case $case_name"
    ;;
esac

usr=$root/usr
data=$usr/share/exorehab
for f in bin/exorehab bin/exorehab-cli share/exorehab/config/default.yaml \
    share/exorehab/config/drives.yaml share/exorehab/exercises/paper.yaml \
    share/applications/exorehab.desktop share/icons/hicolor/scalable/apps/exorehab.svg; do
    [ -f "$usr/$f" ] || fail "not installed: /usr/$f ($(cd "$root" && find . -type f | sort))"
done
[ ! -e "$data/.build-tree" ] || fail "the build tree's marker was installed"
grep -q "^Exec=exorehab$" "$usr/share/applications/exorehab.desktop" || fail "desktop Exec"
desktop-file-validate "$usr/share/applications/exorehab.desktop" >"$work/desktop.txt" 2>&1 ||
    fail "desktop-file-validate: $(cat "$work/desktop.txt")"
# Neither tree may be named in what was installed (no compile-time resource path).
for tree in "$source" "$build"; do
    if grep -rlF -- "$tree" "$root" >"$work/leaks.txt"; then
        fail "installed files name $tree: $(cat "$work/leaks.txt")"
    fi
done

# The programs run from a copy elsewhere, as they would from /usr.
marker="# installed copy checked by install_test.sh ($case_name)"
echo "$marker" >>"$data/config/default.yaml"
mkdir -p "$work/home" "$work/cwd"
run() {
    (cd "$work/cwd" && env -i PATH=/usr/bin:/bin HOME="$work/home" XDG_DATA_HOME="$work/home/data" \
        LANG=C.UTF-8 QT_QPA_PLATFORM=offscreen "$@")
}
run "$usr/bin/exorehab" --help >"$work/gui-help.txt" 2>&1 || fail "exorehab --help: $(cat "$work/gui-help.txt")"
grep -q -- "--config FILE" "$work/gui-help.txt" || fail "exorehab --help: $(cat "$work/gui-help.txt")"
cli=$usr/bin/exorehab-cli
run "$cli" demo >"$work/demo.txt" 2>&1 || fail "exorehab-cli demo: $(cat "$work/demo.txt")"
grep -q "s2, reusing weights" "$work/demo.txt" || fail "demo output: $(cat "$work/demo.txt")"
grep -qF "$work/home/data/exorehab/exorehab.sqlite" "$work/demo.txt" ||
    fail "demo's database is not in XDG_DATA_HOME: $(cat "$work/demo.txt")"
run "$cli" --help >"$work/cli-help.txt" 2>&1 || fail "exorehab-cli --help"
run "$cli" simulate --help >"$work/simulate-help.txt" 2>&1 || fail "simulate --help"
grep -qF "$data/config/default.yaml" "$work/simulate-help.txt" ||
    fail "simulate --help does not name the installed defaults: $(cat "$work/simulate-help.txt")"

# A recorded session keeps the installed defaults.
run "$cli" subject add --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88 \
    >"$work/subject.txt" 2>&1 || fail "subject add: $(cat "$work/subject.txt")"
run "$cli" session run --subject S2 --exercise paper --duration 2 >"$work/session.txt" 2>&1 ||
    fail "session run: $(cat "$work/session.txt")"
run "$cli" session export --id 1 --json "$work/session.json" >"$work/export.txt" 2>&1 ||
    fail "session export: $(cat "$work/export.txt")"
grep -qF "config_file: $data/config/default.yaml" "$work/session.json" ||
    fail "the snapshot does not name the installed default.yaml ($data/config/default.yaml): $(grep -o 'config_file: [^\\]*' "$work/session.json")"
grep -qF "$marker" "$work/session.json" ||
    fail "the snapshot does not hold the installed default.yaml's text"
echo "PASS: $case_name"
rm -rf "$work"
