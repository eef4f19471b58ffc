#!/usr/bin/env bash
# cli_assess_test.sh CASE CLI WORKDIR: `exorehab-cli assess` end to end (issue 21).
set -uo pipefail
case_name=$1
cli=$2
work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

fail() { echo "FAIL: $*"; exit 1; }

expect_error() {
    local needle=$1
    shift
    if "$cli" "$@" >out.txt 2>err.txt; then fail "'$*' exited 0"; fi
    grep -qF -- "$needle" err.txt || fail "'$*' did not say '$needle'; stderr: $(cat err.txt)"
}

cat >issue.yaml <<'YAML'
subject:
  mass: 80
  height: 1.75
  passive:
    shoulder: {stiffness: 3.0, damping: 0.4, rest_angle: 0.2}
    elbow: {stiffness: 6.0, damping: 0.6, rest_angle: 1.2}
  reflex:
    elbow: {gain: 2.0, threshold_velocity: 0.8}
YAML

case $case_name in
assess_subject_file)
    "$cli" assess --subject issue.yaml --velocity-noise 0.01 --seed 3 --repeats 2 --hold 0.5 \
        --json out.json --csv log.csv >out.txt 2>err.txt || fail "assess failed: $(cat err.txt)"
    grep -q "^  elbow: stiffness [-0-9.]* \\[" out.txt || fail "no elbow figures: $(cat out.txt)"
    grep -q "^truth (the simulated subject):" out.txt || fail "no truth printed: $(cat out.txt)"
    grep -q "threshold [-0-9.]* \[" out.txt || fail "no threshold printed: $(cat out.txt)"
    for key in '"shoulder"' '"elbow"' '"stiffness"' '"damping"' '"rest_angle"' '"reflex_gain"' \
        '"reflex_threshold"' '"ci_low"' '"ci_high"' '"value"' '"r2"' '"truth"'; do
        grep -qF "$key" out.json || fail "out.json lacks $key"
    done
    # The elbow's fitted reflex gain is near the file's 2.0 N m s/rad.
    gain=$(sed -n 's/^  elbow: stiffness .* reflex gain \([-0-9.]*\) \[.*/\1/p' out.txt | head -1)
    awk -v g="$gain" 'BEGIN { exit !(g > 1.6 && g < 2.4) }' ||
        fail "elbow reflex gain $gain not within 20 % of 2: $(cat out.txt)"
    head -1 log.csv | grep -q "u_meas" || fail "log.csv has no header with u_meas"
    ;;
assess_bad_subject_file)
    printf 'subject:\n  mass: 80\n  height: 1.75\n  reflex:\n    elbow: {gain: 2, treshold_velocity: 1}\n' >typo.yaml
    expect_error "typo.yaml:5: unknown key 'subject.reflex.elbow.treshold_velocity'" assess --subject typo.yaml
    printf 'subject:\n  mass: 80\n  height: 1.75\n  passive:\n    elbow: {stiffness: -3}\n' >neg.yaml
    expect_error "'subject.passive.elbow.stiffness' must be between 0 and 200 N m/rad (got -3)" \
        assess --subject neg.yaml
    expect_error "cannot read 'missing.yaml'" assess --subject missing.yaml
    ;;
assess_bad_options)
    expect_error "sim or can-emulated" assess --subject s1 --backend can:vcan0
    expect_error "repeats must be between 1 and 20" assess --subject s1 --repeats 0
    expect_error "must be above slow_velocity" assess --subject s1 --fast-velocity 0.1
    ;;
*)
    fail "unknown case $case_name"
    ;;
esac
echo "ok: $case_name"
