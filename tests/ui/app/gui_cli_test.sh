#!/usr/bin/env bash
# gui_cli_test.sh CASE EXOREHAB WORKDIR: the `exorehab` executable's command line.
set -uo pipefail
case_name=$1
app=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

case $case_name in
help)
    env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$app" --help >out.txt 2>err.txt ||
        fail "--help exited $?: $(cat err.txt)"
    grep -q "Usage: exorehab" out.txt || fail "no usage: $(cat out.txt)"
    grep -q -- "--db FILE" out.txt || fail "--db not described"
    grep -q -- "--lang en|fr" out.txt || fail "--lang not described"
    grep -q -- "--idle-lock-minutes M" out.txt || fail "--idle-lock-minutes not described"
    grep -q -- "--station NAME" out.txt || fail "--station not described"
    ;;
no_display)
    env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM HOME="$work" XDG_DATA_HOME="$work/data" \
        "$app" --db "$work/x.sqlite" >out.txt 2>err.txt
    rc=$?
    [ "$rc" -eq 1 ] || fail "exit code $rc, expected 1; stderr: $(cat err.txt)"
    grep -qF "exorehab: no display available (DISPLAY is not set)" err.txt || fail "stderr: $(cat err.txt)"
    grep -qF "xvfb-run $app" err.txt || fail "no xvfb-run hint naming how it was run: $(cat err.txt)"
    [ ! -e "$work/x.sqlite" ] || fail "the database was created without a window"
    ;;
remembers_db)
    # --db is remembered once it opened: the next start without it opens the same database.
    export HOME="$work" XDG_DATA_HOME="$work/data" XDG_CONFIG_HOME="$work/config"
    export QT_QPA_PLATFORM=offscreen
    timeout 6 "$app" --db "$work/given.sqlite" >out.txt 2>err.txt
    [ -e given.sqlite ] || fail "the given database was not opened: $(cat err.txt)"
    grep -rqF "$work/given.sqlite" config || fail "--db not remembered: $(ls -R config)"
    timeout 6 "$app" >out.txt 2>err.txt
    grep -q "cannot open the database" err.txt && fail "the remembered database: $(cat err.txt)"
    [ -e data/exorehab/exorehab.sqlite ] && fail "the default file was opened, not the remembered one"
    grep -qF "database $work/given.sqlite (remembered from an earlier --db" \
        data/exorehab/logs/exorehab.log || fail "log: $(cat data/exorehab/logs/exorehab.log)"
    ;;
remembers_station)
    # --station names this station and is remembered as the setting station.name.
    export HOME="$work" XDG_DATA_HOME="$work/data" XDG_CONFIG_HOME="$work/config"
    export QT_QPA_PLATFORM=offscreen
    timeout 6 "$app" --db "$work/x.sqlite" --station room-9 >out.txt 2>err.txt
    grep -rqF "station.name=room-9" config || fail "--station not remembered: $(cat config/*/*)"
    timeout 6 "$app" >out.txt 2>err.txt
    [ "$(grep -c "station room-9" data/exorehab/logs/exorehab.log)" -eq 2 ] ||
        fail "the remembered name not used: $(cat data/exorehab/logs/exorehab.log)"
    "$app" --station "" >out.txt 2>err.txt && fail "an empty --station was taken"
    grep -qF -- "--station: a station's name is 1 to 64 characters" err.txt ||
        fail "stderr: $(cat err.txt)"
    ;;
installed_hints)
    # Run as an installed user runs it: found on PATH, so the hints say "xvfb-run exorehab".
    mkdir -p bin && ln -sf "$app" bin/exorehab
    env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM PATH="$work/bin:$PATH" exorehab --help \
        >out.txt 2>err.txt || fail "--help exited $?: $(cat err.txt)"
    grep -qxF "Without a display: xvfb-run exorehab" out.txt || fail "help's hint: $(tail -1 out.txt)"
    grep -q "build/" out.txt && fail "an installed copy is told about a build tree: $(cat out.txt)"
    env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM HOME="$work" XDG_DATA_HOME="$work/data" \
        PATH="$work/bin:$PATH" exorehab >out.txt 2>err.txt
    grep -qF "headless with: xvfb-run exorehab" err.txt || fail "no-display hint: $(cat err.txt)"
    ;;
version)
    env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$app" --version >out.txt 2>err.txt ||
        fail "--version exited $?: $(cat err.txt)"
    grep -qE '^exorehab [0-9]+\.[0-9]+\.[0-9]+( \(commit [0-9a-f]{12}\))?$' out.txt ||
        fail "version line: $(cat out.txt)"
    ;;
bad_option)
    "$app" --lang de >out.txt 2>err.txt
    rc=$?
    [ "$rc" -eq 1 ] || fail "exit code $rc, expected 1"
    grep -qF -- "--lang takes en or fr (got 'de')" err.txt || fail "stderr: $(cat err.txt)"
    ;;
bad_window_freeze)
    "$app" --inject window-freeze:abc@2 >out.txt 2>err.txt
    rc=$?
    [ "$rc" -eq 1 ] || fail "exit code $rc, expected 1"
    grep -qF -- "expected window-freeze:MS@SECONDS" err.txt || fail "stderr: $(cat err.txt)"
    ;;
bad_idle_lock)
    "$app" --idle-lock-minutes 0 >out.txt 2>err.txt
    rc=$?
    [ "$rc" -eq 1 ] || fail "exit code $rc, expected 1"
    grep -qF -- "--idle-lock-minutes takes a number of minutes above 0" err.txt ||
        fail "stderr: $(cat err.txt)"
    ;;
*)
    fail "unknown case $case_name"
    ;;
esac
echo "ok: $case_name"
