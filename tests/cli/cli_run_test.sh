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
# verifies: RC-8
run_estop)
    "$cli" run --subject s2 --duration 6 --inject estop@2 --json run.json >out.txt 2>err.txt ||
        fail "run failed: $(cat err.txt)"
    has '"final_state": "aborted"' run.json
    has '"code": "emergency_stop"' run.json
    has '"code": "safe_state_reached"' run.json
    ;;
# verifies: RC-5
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
# The station check (issue 27): the JSON's top-level keys, kept in the database per station.
# verifies: RC-58
station_check_json)
    EXOREHAB_STATION=bench-7 "$cli" station check --duration 0.5 --json check.json \
        --db st.sqlite >out.txt 2>err.txt || fail "station check failed: $(cat err.txt)"
    jq -e '(.timing | has("wakeup_p99_us") and has("longest_gap_ms") and has("ok"))
        and (.timing.ok | type == "boolean") and (.timing.wakeup_p99_us | type == "number")
        and (.realtime | has("scheduling") and has("memory_locked"))
        and (.realtime.scheduling == "SCHED_FIFO" or .realtime.scheduling == "SCHED_OTHER")
        and (.can == null) and (.station == "bench-7") and (.checked_at | type == "string")' \
        check.json >/dev/null || fail "station check JSON: $(head -c 800 check.json)"
    has "station check of 'bench-7'" out.txt
    has "kept for station 'bench-7'" out.txt
    "$cli" station check --duration 0.3 --db st.sqlite >out2.txt 2>err.txt ||
        fail "second check failed: $(cat err.txt)"
    ;;
# A stall injected into the check's loop (not waited for): told in plain words with the
# figure, and the check still exits 0 (a session may still start).
# verifies: RC-58
station_check_stall)
    "$cli" station check --duration 0.6 --inject stall:60@0.2 --json check.json --db st.sqlite \
        >out.txt 2>err.txt || fail "station check failed: $(cat err.txt)"
    jq -e '(.timing.ok == false) and (.timing.longest_gap_ms >= 60)
        and ([.findings[].code] | index("long_gap") != null) and (.ok == false)' check.json \
        >/dev/null || fail "stall not found: $(head -c 800 check.json)"
    has "this station held its control loop for" out.txt
    has "a session may end early" out.txt
    has "found (a session may still start)" out.txt
    ;;
# Bad input gets a clear error, and nothing is kept.
station_check_bad_input)
    for args in "--duration -1" "--duration 7200" "--backend foo" "--inject stall:abc@1" \
        "--inject stall:60"; do
        # shellcheck disable=SC2086
        "$cli" station check $args --db st.sqlite >out.txt 2>err.txt &&
            fail "'$args' exited 0"
        case $args in
        "--duration -1") has "--duration" err.txt ;;
        "--duration 7200") has "the check runs 0 to 3600 s" err.txt ;;
        "--backend foo") has "the station check asks can:IFACE" err.txt ;;
        *) has "the station check takes stall:MS@SECONDS" err.txt ;;
        esac
    done
    ;;
# The emulated bench: the drives answer, the wire's bitrate is drives.yaml's.
# verifies: RC-58
station_check_can_emulated)
    "$cli" station check --duration 0.3 --backend can-emulated --json check.json --db st.sqlite \
        >out.txt 2>err.txt || fail "station check failed: $(cat err.txt)"
    jq -e '(.can != null) and (.can.backend == "can-emulated")
        and ([.can.drives[].present] == [true, true]) and (.can.bitrate | type == "number")' \
        check.json >/dev/null || fail "can part: $(head -c 1200 check.json)"
    has "shoulder drive (node" out.txt
    ;;
# `device home`: nothing moves until nobody in the device is confirmed; then the emulated
# bench is homed and its record kept with how that was confirmed.
# verifies: RC-63
device_home_emulated)
    "$cli" device home --backend can-emulated --db dev.sqlite </dev/null >out.txt 2>err.txt &&
        fail "homed without the confirmation"
    has "no patient may be in the device. Confirm it with --no-patient" err.txt
    "$cli" device show --db dev.sqlite >show.txt 2>err.txt || fail "show failed: $(cat err.txt)"
    has "no commissioning record for station" show.txt
    "$cli" device home --backend can-emulated --no-patient --db dev.sqlite --json home.json \
        >out.txt 2>err.txt || fail "homing failed: $(cat err.txt)"
    has "homed: sessions may start" out.txt
    jq -e '(.ok == true) and ([.drives[].homed] == [true, true])' home.json >/dev/null ||
        fail "record: $(head -c 800 home.json)"
    "$cli" device show --db dev.sqlite >show.txt 2>err.txt || fail "show failed: $(cat err.txt)"
    has "homed; serials 0x" show.txt
    has "no patient: --no-patient" show.txt
    "$cli" device home --backend sim --no-patient --db dev.sqlite >out.txt 2>err.txt &&
        fail "homed the simulator"
    has "the device's drives are on CAN" err.txt
    ;;
# verifies: RC-24
run_rom_options)
    "$cli" simulate --subject s2 --duration 2 --rom-elbow 0.46 1.2 --json sim.json >out.txt \
        2>err.txt || fail "simulate with --rom-elbow failed: $(cat err.txt)"
    has '"final_state": "completed"' sim.json
    "$cli" run --subject s2 --duration 2 --rom-shoulder -0.1 0.7 --rom-elbow 0.46 1.2 \
        >out.txt 2>err.txt || fail "run with --rom-* failed: $(cat err.txt)"
    for args in "simulate --rom-elbow 1.2 0.46" "run --rom-shoulder -2 1" \
        "simulate --rom-shoulder 0 0.5" "run --rom-elbow 1" "simulate --plant payload-arm --rom-elbow 0 1"; do
        # shellcheck disable=SC2086
        "$cli" $args --duration 1 >out.txt 2>err.txt && fail "'$args' exited 0"
        case $args in
        *"1.2 0.46") has "--rom-elbow 1.2 0.46: MIN must be a number below MAX" err.txt ;;
        *"-2 1") has "inside the device's range for the shoulder" err.txt ;;
        *"0 0.5") has "does not fit the range of motion given by --rom-shoulder" err.txt ;;
        *"--rom-elbow 1") has "--rom-elbow" err.txt ;;
        *payload-arm*) has "not for --plant payload-arm" err.txt ;;
        esac
    done
    ;;
run_ramp_in)
    cat >ramp.yaml <<'YAML'
exercise:
  name: gentle
  duration: 8
  ramp_in: 3
  shoulder: {A: 0.4, B: 0.3, omega: 0.6, phi: 1.2}
  elbow: {A: 0.9, B: 0.3, omega: 0.6, phi: 0.4}
YAML
    "$cli" simulate --subject s2 --exercise ramp.yaml --csv sim.csv >out.txt 2>err.txt ||
        fail "simulate with ramp_in failed: $(cat err.txt)"
    # Where the exercise starts (t = 0, after the approach): q_des is the centre A, at rest.
    awk -F, '$1 == "0" { found = 1; exit !($6 == 0.4 && $7 == 0.9 && $24 == 0 && $25 == 0) }
             END { if (!found) exit 1 }' sim.csv ||
        fail "the exercise's start: $(grep '^0,' sim.csv | cut -d, -f1-7)"
    # `exercise add` keeps the file's ramp-in unless --ramp-in is given.
    "$cli" exercise add --db ex.sqlite --name gentle --file ramp.yaml >out.txt 2>err.txt ||
        fail "exercise add: $(cat err.txt)"
    "$cli" exercise add --db ex.sqlite --name quick --file ramp.yaml --ramp-in 1.5 >out.txt \
        2>err.txt || fail "exercise add --ramp-in: $(cat err.txt)"
    "$cli" exercise list --db ex.sqlite >list.txt 2>err.txt || fail "exercise list"
    grep -qE '^gentle +8.0s +3.0s' list.txt || fail "gentle's ramp-in: $(cat list.txt)"
    grep -qE '^quick +8.0s +1.5s' list.txt || fail "quick's ramp-in: $(cat list.txt)"
    sed 's/ramp_in: 3/ramp_in: 9/' ramp.yaml >long.yaml
    "$cli" simulate --exercise long.yaml >out.txt 2>err.txt && fail "a ramp-in longer than the exercise was run"
    has "'exercise.ramp_in' (9 s) must be shorter than 'exercise.duration' (8 s)" err.txt
    sed 's/ramp_in: 3/ramp_in: -1/' ramp.yaml >neg.yaml
    "$cli" run --exercise neg.yaml >out.txt 2>err.txt && fail "a negative ramp-in was run"
    has "'exercise.ramp_in' must be 0 (no ramp-in) or a positive number of seconds" err.txt
    ;;
# verifies: RC-12
run_stall)
    # One 15 ms stall: a warning, and the session completes. One of 30 ms: the smooth stop.
    "$cli" run --realtime --subject s2 --duration 1.5 --inject stall:15@0.5 --json warn.json \
        >out.txt 2>err.txt || fail "run failed: $(cat err.txt)"
    has '"final_state": "completed"' warn.json
    has '"code": "control_stall"' warn.json
    has '"control_gap"' warn.json
    has '"longest_gap_ms"' warn.json
    has '"gap_histogram_ms"' warn.json
    "$cli" run --realtime --subject s2 --duration 1.5 --inject stall:30@0.5 --json stop.json \
        >out.txt 2>err.txt || fail "run failed: $(cat err.txt)"
    has '"final_state": "ended_early"' stop.json
    has '"code": "control_gap"' stop.json
    has 'timing: the control loop was held for 3' stop.json
    has '(limit 25 ms)' stop.json
    ;;
# verifies: RC-13 RC-39
run_stall_refusals)
    if "$cli" run --duration 1 --inject stall:30@0.5 >out.txt 2>err.txt; then fail "accepted"; fi
    has "a stall needs a paced session (--realtime" err.txt
    if "$cli" run --realtime --duration 1 --inject stall:x@0.5 >out.txt 2>err.txt; then
        fail "accepted"
    fi
    has "expected stall:MS@SECONDS" err.txt
    printf 'safety:\n  max_consecutive_overruns: 10\n' >old.yaml
    if "$cli" simulate --config old.yaml --duration 1 >out.txt 2>err.txt; then fail "accepted"; fi
    has "'safety.max_consecutive_overruns' is gone" err.txt
    has "'safety.max_control_gap'" err.txt
    # The drives (50 ms heartbeat timeout, 10 ms heartbeat) must stop after the application.
    printf 'safety:\n  max_control_gap: 0.045\n' >late.yaml
    if "$cli" simulate --backend can-emulated --config late.yaml --duration 1 >out.txt \
        2>err.txt; then fail "accepted"; fi
    has "safety.max_control_gap (45 ms) must be below the drives' master_heartbeat_timeout_ms" err.txt
    "$cli" simulate --config late.yaml --duration 1 >out.txt 2>err.txt ||
        fail "the simulator has no drives to outlast: $(cat err.txt)"
    printf 'safety:\n  stall_warning: 0.03\n' >warn.yaml
    if "$cli" simulate --config warn.yaml --duration 1 >out.txt 2>err.txt; then fail "accepted"; fi
    has "safety.stall_warning (0.03 s) must be below safety.max_control_gap (0.025 s)" err.txt
    printf 'safety:\n  max_missed_share: 1.5\n' >share.yaml
    if "$cli" simulate --config share.yaml --duration 1 >out.txt 2>err.txt; then fail "accepted"; fi
    has "safety.max_missed_share must be a share between 0 and 1" err.txt
    ;;
# verifies: RC-25
run_approach)
    # On by default: the run's JSON says so; off: the step start, as the paper measures it.
    "$cli" simulate --subject s2 --duration 2 --json on.json --csv on.csv >out.txt 2>err.txt ||
        fail "simulate failed: $(cat err.txt)"
    grep -A2 '"approach"' on.json | grep -q '"used": true' || fail "approach: $(grep -A3 approach on.json)"
    sed -n 2p on.csv | grep -q '^-' || fail "the CSV does not start on the approach: $(sed -n 2p on.csv)"
    "$cli" simulate --subject s2 --duration 2 --approach off --json off.json --csv off.csv \
        >out.txt 2>err.txt || fail "simulate --approach off failed: $(cat err.txt)"
    grep -A2 '"approach"' off.json | grep -q '"used": false' || fail "approach off: $(grep -A3 approach off.json)"
    sed -n 2p off.csv | grep -q '^0,' || fail "the step start's CSV: $(sed -n 2p off.csv)"
    printf 'session:\n  approach: off\n' >off.yaml
    "$cli" simulate --subject s2 --duration 2 --config off.yaml --json cfg.json >out.txt \
        2>err.txt || fail "session.approach: off failed: $(cat err.txt)"
    grep -A2 '"approach"' cfg.json | grep -q '"used": false' || fail "session.approach: off ignored"
    # Both replay digit for digit, each with its own start.
    for mode in on off; do
        "$cli" replay --approach $mode --in $mode.csv --out replay-$mode.csv >/dev/null 2>err.txt ||
            fail "replay --approach $mode failed: $(cat err.txt)"
        cut -d, -f10-23 $mode.csv >expected.csv
        cut -d, -f2-15 replay-$mode.csv >got.csv
        diff -q expected.csv got.csv >/dev/null ||
            fail "replay --approach $mode differs: $(diff expected.csv got.csv | head -5)"
    done
    if "$cli" replay --in off.csv --out x.csv >out.txt 2>err.txt; then fail "replayed a step start"; fi
    has "replay it with --approach off" err.txt
    if "$cli" simulate --approach maybe --duration 1 >out.txt 2>err.txt; then fail "accepted"; fi
    has "--approach" err.txt
    ;;
*)
    fail "unknown case $case_name"
    ;;
esac
echo "PASS: $case_name"
