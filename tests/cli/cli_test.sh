#!/usr/bin/env bash
# cli_test.sh CASE CLI WORKDIR: one end-to-end check of exorehab-cli.
set -uo pipefail
case_name=$1
cli=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

fail() { echo "FAIL: $*"; exit 1; }

# expect_error "text in stderr" args...: the command must exit non-zero and say why.
expect_error() {
    local needle=$1
    shift
    if "$cli" "$@" >out.txt 2>err.txt; then fail "'$*' exited 0"; fi
    grep -qF -- "$needle" err.txt || fail "'$*' did not say '$needle'; stderr: $(cat err.txt)"
}

case $case_name in
version)
    "$cli" --version >out.txt 2>err.txt || fail "--version exited $?: $(cat err.txt)"
    grep -qE '^exorehab-cli [0-9]+\.[0-9]+\.[0-9]+( \(commit [0-9a-f]{12}\))?$' out.txt ||
        fail "version line: $(cat out.txt)"
    # In this checkout the commit is known, and it is this one.
    if commit=$(git -C "$(dirname "$0")" rev-parse --short=12 HEAD 2>/dev/null); then
        grep -qF "(commit $commit)" out.txt || fail "not this commit ($commit): $(cat out.txt)"
    fi
    ;;
unknown_option)
    expect_error "--bogus" simulate --bogus 1
    ;;
unknown_subject)
    expect_error "MASS:HEIGHT" simulate --subject s9
    ;;
# verifies: RC-39
bad_config_key)
    printf 'controller:\n  delta: 0.2\n  detla: 0.1\n' >bad.yaml
    expect_error "bad.yaml:3: unknown key 'controller.detla'" simulate --config bad.yaml
    printf 'controller:\n  K: [1.0, -2.0]\n' >neg.yaml
    expect_error "controller.K[1] must be a positive number" simulate --config neg.yaml
    ;;
# verifies: RC-24
bad_exercise)
    cat >wide.yaml <<'YAML'
exercise:
  name: too-wide
  duration: 10
  shoulder: {A: 0.3, B: 0.3, omega: 0.4, phi: 0}
  elbow: {A: 2.2, B: 0.5, omega: 0.5, phi: 0}
YAML
    expect_error "joint 2 (elbow)" simulate --exercise wide.yaml
    expect_error "above the range-of-motion maximum" simulate --exercise wide.yaml
    expect_error "cannot read 'nope.yaml'" simulate --exercise nope.yaml
    ;;
missing_weights)
    expect_error "--weights-in nothing.bin" simulate --weights-in nothing.bin --duration 1
    ;;
simulate_outputs)
    "$cli" simulate --subject s1 --duration 2 --csv run.csv --json run.json --weights-out w.bin \
        >out.txt 2>err.txt || fail "simulate failed: $(cat err.txt)"
    required="t,q_1,q_2,dq_1,dq_2,q_des_1,q_des_2,u_1,u_2,u_nn_1,u_nn_2,u_sm_1,u_sm_2,s_norm,w_norm,theta_1,theta_2,theta_3,theta_4,theta_5,theta_6,theta_7,theta_8"
    head -1 run.csv | grep -q "^$required" || fail "CSV header: $(head -1 run.csv)"
    # The exercise's 2 s from t = 0, after the approach's rows (t < 0).
    rows=$(awk -F, 'NR > 1 && $1 >= 0' run.csv | wc -l)
    [ "$rows" -eq 2000 ] || fail "expected 2000 rows from t = 0, got $rows"
    for key in rms_error rms_error_after_10s max_abs_error peak_abs_u last_time_s_above_delta \
        peak_s_norm integral_s_norm final_w_norm steps wall_time_s; do
        grep -q "\"$key\"" run.json || fail "JSON lacks $key"
    done
    [ -s w.bin ] || fail "no weights written"
    ;;
replay_adds_the_hold)
    # The hold carries the arm of a cold NN-ITSM at first: recorded, and added back by replay.
    "$cli" simulate --subject s2 --duration 3 --csv run.csv >/dev/null 2>err.txt ||
        fail "simulate failed: $(cat err.txt)"
    "$cli" replay --exercise paper --in run.csv --out replay.csv >/dev/null 2>err.txt ||
        fail "replay failed: $(cat err.txt)"
    col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
    for name in u_hold_1 u_cmd_1 u_cmd_2; do
        [ -n "$(col run.csv $name)" ] || fail "simulate's CSV has no $name"
        [ -n "$(col replay.csv $name)" ] || fail "replay's CSV has no $name"
    done
    first_hold=$(sed -n 2p run.csv | cut -d, -f"$(col run.csv u_hold_2)")
    awk -v h="$first_hold" 'BEGIN { exit !(h > 1.0) }' || fail "no hold at the first cycle: $first_hold"
    paste -d, <(cut -d, -f"$(col run.csv u_cmd_1),$(col run.csv u_cmd_2)" run.csv) \
        <(cut -d, -f"$(col replay.csv u_cmd_1),$(col replay.csv u_cmd_2)" replay.csv) |
        awk -F, 'NR > 1 { for (i = 1; i <= 2; ++i) { d = $i - $(i + 2); if (d < 0) d = -d;
                 if (d > 1e-9) { print NR ": " $0; exit 1 } } }' ||
        fail "replay's command differs from the session's"
    ;;
replay_reproduces_simulate)
    "$cli" simulate --subject s2 --duration 3 --csv run.csv >/dev/null 2>err.txt ||
        fail "simulate failed: $(cat err.txt)"
    "$cli" replay --exercise paper --in run.csv --out replay.csv >/dev/null 2>err.txt ||
        fail "replay failed: $(cat err.txt)"
    # Same measurements in, same controller: u_nn .. theta_8 must match to the digit.
    cut -d, -f10-23 run.csv >expected.csv
    cut -d, -f2-15 replay.csv >got.csv
    diff -q expected.csv got.csv >/dev/null || fail "replay differs: $(diff expected.csv got.csv | head -5)"
    printf 't,q_1,q_2,dq_1,dq_2\n0,0,0.78,0,0\n0.002,0,0.78,0,0\n' >gap.csv
    expect_error "one row per 0.001 s" replay --in gap.csv --out x.csv
    printf 't,q_1,dq_1\n0,0,0\n' >cols.csv
    expect_error "missing column 'q_2'" replay --in cols.csv --out x.csv
    ;;
# verifies: RC-28
mismatched_weights_refused)
    "$cli" simulate --subject s2 --duration 1 --weights-out w.bin >/dev/null 2>err.txt ||
        fail "simulate failed: $(cat err.txt)"
    printf 'controller:\n  hidden: {M: 8}\n' >big.yaml
    expect_error "hidden sizes M=5, C=5, G=5, D=5; this controller has M=8" \
        simulate --config big.yaml --weights-in w.bin --duration 1
    head -c 40 w.bin >cut.bin
    expect_error "truncated" simulate --weights-in cut.bin --duration 1
    ;;
seed001_payload_arm_csv)
    # The study as the paper runs it: the arm starts on its line (no approach).
    "$cli" simulate --plant payload-arm --controller berghuis --payload 1.5 --velocity-noise 0.05 \
        --seed 3 --approach off --csv run.csv --json run.json >out.txt 2>err.txt ||
        fail "simulate failed: $(cat err.txt)"
    head -1 run.csv | grep -q ",s_norm,w_norm,param_1,dq_des_1," || fail "CSV header: $(head -1 run.csv)"
    rows=$(($(wc -l <run.csv) - 1))
    [ "$rows" -eq 6000 ] || fail "expected 6000 rows (6 s), got $rows"
    for key in '"plant": "payload-arm"' '"trajectory": "line"' '"payload": 1.5' \
        '"parameter_drift_per_s"' '"controller": "berghuis"'; do
        grep -qF "$key" run.json || fail "JSON lacks $key"
    done
    printf 'controller:\n  kind: pd\n  pd: {kp: [150, 100], kd: [30, 20]}\n' >pd.yaml
    "$cli" simulate --subject s2 --config pd.yaml --duration 1 --csv pd.csv >/dev/null 2>err.txt ||
        fail "pd failed: $(cat err.txt)"
    head -1 pd.csv | grep -q ",w_norm,dq_des_1," || fail "PD has no parameters: $(head -1 pd.csv)"
    ;;
seed001_bad_options)
    expect_error "berghuis-known" simulate --controller pid
    expect_error "--plant payload-arm" simulate --trajectory line
    expect_error "--payload is for --plant payload-arm" simulate --payload 1
    expect_error "unknown plant 'arm'" simulate --plant arm
    ;;
check_gains)
    "$cli" check-gains --plant payload-arm --payload-range 0:2 --lambda0 0.5 --kp 75 --kd 40 \
        >out.txt 2>err.txt || fail "the paper's settings failed: $(cat out.txt err.txt)"
    grep -q "M_M = 19\.[0-9]*, C_M = 4\.[0-9]*" out.txt || fail "bounds: $(cat out.txt)"
    grep -q "^(4) .*: holds" out.txt || fail "(4): $(cat out.txt)"
    grep -q "^(7) .*: holds" out.txt || fail "(7): $(cat out.txt)"
    expect_error "gain condition (4) fails" check-gains --plant payload-arm --payload-range 0:2 \
        --lambda0 1 --kp 75 --kd 40
    expect_error "MIN:MAX" check-gains --payload-range 2:0
    ;;
can_backend_without_kernel_support)
    start=$(date +%s%N)
    if "$cli" run --realtime --duration 1 --backend can:can0 >out.txt 2>err.txt; then
        fail "can:can0 exited 0"
    fi
    elapsed_ms=$((($(date +%s%N) - start) / 1000000))
    grep -qE "kernel has no SocketCAN support|no CAN interface 'can0'" err.txt ||
        fail "no clear reason; stderr: $(cat err.txt)"
    [ "$elapsed_ms" -lt 1000 ] || fail "took $elapsed_ms ms (more than a second)"
    # A real interface is never driven free-running: refused, with the command to use.
    expect_error "only ever driven paced and supervised" simulate --duration 1 --backend can:can0
    expect_error "exorehab-cli run --backend can:can0 --realtime" run --duration 1 --backend can:can0
    expect_error "expected sim, can-emulated or can:IFACE" simulate --backend canbus
    expect_error "--can-log needs a CAN backend" simulate --can-log x.log --duration 1
    ;;
can_emulated_session)
    # The emulated drives power up with the command: not homed, so refused, naming what to do.
    expect_error "has not been homed since the drive's power-on" \
        simulate --subject s2 --duration 1 --backend can-emulated
    "$cli" simulate --subject s2 --duration 2 --backend can-emulated --home --can-log run.log \
        --json run.json >out.txt 2>err.txt || fail "can-emulated failed: $(cat err.txt)"
    grep -qF '"backend": "can-emulated"' run.json || fail "JSON lacks the backend"
    grep -qF '"outcome": "homed"' run.json || fail "JSON lacks the commissioning record"
    bad=$(grep -cvE '^\([0-9]+\.[0-9]{6}\) can0 [0-9A-F]{3}#([0-9A-F]{2})*$' run.log)
    [ "$bad" -eq 0 ] || fail "$bad lines not in candump format: $(grep -vE '#' run.log | head -2)"
    # A SYNC for every control cycle of the session (the 2 s exercise, then the stop and the
    # return to rest), and before them those of the commissioning and the start checks.
    syncs=$(grep -c ' can0 080#$' run.log)
    cycles=$(grep -o '"cycles": [0-9]*' run.json | head -1 | grep -o '[0-9]*$')
    [ "$cycles" -gt 2000 ] || fail "expected more than 2000 cycles, got $cycles"
    [ "$syncs" -gt "$cycles" ] || fail "expected more than $cycles SYNC frames, got $syncs"
    grep -q ' can0 181#' run.log || fail "no TPDO1 of node 1"
    grep -q ' can0 202#' run.log || fail "no RPDO1 (the setpoint) of node 2"
    grep -q ' can0 302#1F00' run.log || fail "no RPDO2 starting a homing (controlword 0x001F)"
    grep -q ' can0 301#0F000080' run.log || fail "no RPDO2 releasing node 1's brake"
    grep -q ' can0 701#05$' run.log || fail "no heartbeat of node 1"
    printf 'drives:\n  elbow:\n    node_id: 7\n    gear_raito: 2\n' >typo.yaml
    expect_error "unknown key 'drives.elbow.gear_raito'" simulate --backend can-emulated --drives typo.yaml
    ;;
*)
    fail "unknown case $case_name"
    ;;
esac
echo "PASS: $case_name"
