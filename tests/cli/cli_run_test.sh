#!/usr/bin/env bash
# cli_run_test.sh CASE CLI WORKDIR: end-to-end checks of `run` and `timing-baseline`.
set -uo pipefail
case_name=$1
cli=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
export XDG_DATA_HOME="$work/data"  # logs go here, not into the user's folder

fail() { echo "FAIL: $*"; exit 1; }
has() { grep -qF -- "$1" "$2" || fail "$2 lacks '$1': $(head -c 600 "$2")"; }

case $case_name in
run_completes)
    "$cli" run --subject s1 --duration 3 --json run.json --csv run.csv >out.txt 2>err.txt ||
        fail "run failed: $(cat err.txt)"
    for key in '"final_state": "completed"' '"events"' '"timing"' '"period_us"' \
        '"wakeup_latency_us"' '"compute_us"' '"overruns"' '"p99"' '"rms_error_after_10s"' \
        '"code": "state_changed"' '"message": "stopping -> completed"'; do
        has "$key" run.json
    done
    head -1 run.csv | grep -q '^t,q_1,q_2,dq_1,dq_2,q_des_1,q_des_2,u_1,u_2,u_nn_1' ||
        fail "CSV header: $(head -1 run.csv)"
    [ -s "$XDG_DATA_HOME/exorehab/logs/exorehab.log" ] || fail "no log file"
    has "stopping -> completed" "$XDG_DATA_HOME/exorehab/logs/exorehab.log"
    ;;
run_estop)
    "$cli" run --subject s2 --duration 6 --inject estop@2 --json run.json >out.txt 2>err.txt ||
        fail "run failed: $(cat err.txt)"
    has '"final_state": "aborted"' run.json
    has '"code": "emergency_stop"' run.json
    has '"code": "safe_state_reached"' run.json
    ;;
run_nan)
    "$cli" run --subject s2 --duration 6 --inject nan@1.5 --json run.json >out.txt 2>err.txt ||
        fail "run failed: $(cat err.txt)"
    has '"final_state": "aborted"' run.json
    has '"code": "non_finite"' run.json
    has '"t": 1.5' run.json
    ;;
run_bad_injection)
    if "$cli" run --inject later --duration 1 >out.txt 2>err.txt; then fail "accepted"; fi
    has "expected NAME@SECONDS" err.txt
    if "$cli" run --inject heartbeat-loss@1 --duration 1 >out.txt 2>err.txt; then fail "accepted"; fi
    has "can-emulated" err.txt
    if "$cli" run --backend floppy --duration 1 >out.txt 2>err.txt; then fail "accepted"; fi
    has "unknown backend 'floppy'" err.txt
    ;;
timing_baseline)
    "$cli" timing-baseline --duration 0.3 --json base.json >out.txt 2>err.txt ||
        fail "timing-baseline failed: $(cat err.txt)"
    has '"wakeup_latency_us"' base.json
    has '"p99"' base.json
    has '"overruns"' base.json
    ;;
*)
    fail "unknown case $case_name"
    ;;
esac
echo "PASS: $case_name"
