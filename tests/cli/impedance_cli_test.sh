#!/usr/bin/env bash
# impedance_cli_test.sh CASE CLI WORKDIR: `session assess` and `session estimate` (issue 21), and
# the fit that `session run` prints.
set -uo pipefail
case_name=$1
cli=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
db=clinic.sqlite

fail() { echo "FAIL: $*"; exit 1; }
run() { "$cli" "$@" --db "$db" >out.txt 2>err.txt || fail "'$*' failed: $(cat err.txt)"; }
expect_error() {
    local needle=$1
    shift
    if "$cli" "$@" >out.txt 2>err.txt; then fail "'$*' exited 0"; fi
    grep -qF -- "$needle" err.txt || fail "'$*' did not say '$needle'; stderr: $(cat err.txt)"
}
add_s2() { run subject add --code S2 --sex M --birth-year 1980 --mass 95 --height 1.88; }

case $case_name in
session_assess)
    add_s2
    run session assess --subject S2
    grep -q "passive stretch assessment" out.txt || fail "assess: $(cat out.txt)"
    grep -q ": completed:" out.txt || fail "assess did not complete: $(cat out.txt)"
    grep -q "stored with the session" out.txt || fail "assess stored nothing: $(cat out.txt)"
    grep -q "  shoulder: stiffness [-0-9.]* \[[-0-9.]*, [-0-9.]*\] N m/rad" out.txt ||
        fail "no shoulder stiffness with its interval: $(cat out.txt)"
    grep -q "  elbow: stiffness" out.txt || fail "no elbow: $(cat out.txt)"
    id=$(sed -n 's/^session \([0-9]*\) .*/\1/p' out.txt)
    [ -n "$id" ] || fail "no session id: $(cat out.txt)"
    # The same log fitted again gives the same figures, and the estimator's JSON.
    assessed=$(grep "  shoulder:" out.txt)
    run session estimate --id "$id" --json fit.json
    grep -q "from a passive stretch assessment" out.txt || fail "estimate: $(cat out.txt)"
    [ "$(grep "  shoulder:" out.txt)" = "$assessed" ] ||
        fail "estimate differs from the stored fit: $(grep "  shoulder:" out.txt) vs $assessed"
    python3 - fit.json <<'PY' || fail "fit.json: $(cat fit.json)"
import json, sys
j = json.load(open(sys.argv[1]))
for joint in ("shoulder", "elbow"):
    for k in ("stiffness", "damping", "rest_angle", "reflex_gain", "reflex_threshold"):
        f = j[joint][k]
        assert f["ci_low"] <= f["value"] <= f["ci_high"], (joint, k, f)
    assert 0.0 <= j[joint]["r2"] <= 1.0
assert j["from_assessment"] is True
PY
    ;;
session_run_prints_fit)
    add_s2
    # A completed ordinary session: the fit stored at its end, printed as `session assess`
    # prints it, with the caveat of its single speed band.
    run session run --subject S2 --duration 15
    grep -q ": completed:" out.txt || fail "session run did not complete: $(cat out.txt)"
    grep -q "^  joint impedance (95 % intervals), stored with the session:$" out.txt ||
        fail "session run printed no fit: $(cat out.txt)"
    for joint in shoulder elbow; do
        grep -q "^  $joint: stiffness [-0-9.]* \[[-0-9.]*, [-0-9.]*\] N m/rad .*R2 [0-9.]*, [0-9]* samples (one speed band: an ordinary session, wider intervals)$" out.txt ||
            fail "no $joint fit with its caveat: $(cat out.txt)"
    done
    # The same lines as `session estimate` prints for that session (one formatter).
    ran=$(grep "^  shoulder:" out.txt)
    run session estimate --id 1
    [ "$(grep "^  shoulder:" out.txt)" = "$ran" ] ||
        fail "session run and session estimate differ: $ran vs $(grep "^  shoulder:" out.txt)"
    # A session that did not complete is not fitted, and says so.
    if "$cli" session run --db "$db" --subject S2 --duration 15 --inject estop@3 >out.txt 2>err.txt; then
        fail "an e-stopped session exited 0"
    fi
    grep -q "^  joint impedance not estimated: only completed sessions are fitted$" out.txt ||
        fail "no reason for the aborted session: $(cat out.txt)"
    ;;
session_estimate_short)
    add_s2
    run session run --subject S2 --duration 2
    # Too short to fit: `session run` itself says why, per joint, with the figures.
    grep -q "^  shoulder: not fitted: too short: the shoulder moved for [0-9.]* s (a fit needs at least 10 s of motion)$" out.txt ||
        fail "session run gave no reason for the shoulder: $(cat out.txt)"
    run session estimate --id 1 --json fit.json
    grep -q "from an ordinary session" out.txt || fail "estimate: $(cat out.txt)"
    # Too short to fit: the reason, never a number.
    grep -q "  shoulder: not fitted: ." out.txt || fail "no reason for the shoulder: $(cat out.txt)"
    grep -q "  elbow: not fitted: ." out.txt || fail "no reason for the elbow: $(cat out.txt)"
    grep -q "stiffness [-0-9]" out.txt && fail "a figure was printed for a session too short: $(cat out.txt)"
    python3 -c "import json,sys; j=json.load(open('fit.json')); s=j['shoulder']; assert not s['fitted'] and s['why_not'].startswith('too short') and s['why_not_code'] == 'too_short' and 0 <= s['why_not_measured'] < s['why_not_needed'] == 10" ||
        fail "fit.json: $(cat fit.json)"
    expect_error "no session with id 9" session estimate --db $db --id 9
    ;;
*)
    fail "unknown case $case_name"
    ;;
esac
echo "ok $case_name"
