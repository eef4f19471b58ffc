#!/usr/bin/env bash
# exorehab-safety trace on a fixture repository: exit 0 and the matrix when the one control
# is verified, 1 with the problem on stderr when its test failed, 2 when a file is missing.
#   safety_tool_test.sh EXOREHAB_SAFETY WORKDIR
set -euo pipefail
tool=$1
work=$2
rm -rf "$work" && mkdir -p "$work/repo/docs/safety" "$work/repo/tests/a"
fail() { echo "FAIL: $*"; exit 1; }
repo=$work/repo
docs=$repo/docs/safety

cat >"$docs/risk-policy.yaml" <<'YAML'
severity: [negligible, minor, serious, critical, catastrophic]
probability: [improbable, remote, occasional, probable, frequent]
acceptability: [AAAAR, AAARU, AARUU, ARUUU, RRUUU]
YAML
cat >"$docs/hazards.yaml" <<'YAML'
hazards:
  - {id: HAZ-1, title: A runaway, hazard: torque, sequence: [a defect], situation: it moves,
     harm: a sprain, severity: 3, probability_before: 4, probability_after: 1}
YAML
cat >"$docs/risk-controls.yaml" <<'YAML'
controls:
  - {id: RC-1, title: A limit, kind: protective measure, description: trips, hazards: [HAZ-1],
     requirements: [REQ-1], where: [tests], status: implemented}
YAML
cat >"$docs/requirements.yaml" <<'YAML'
requirements:
  - {id: REQ-1, title: Limits, text: The software shall trip., status: implemented}
YAML
printf 'external_controls:\n  - {id: EXT-1, title: Stops, provided_by: mechanics, what: stops, hazards: [HAZ-1]}\n' \
    >"$docs/device-limits.yaml"
printf 'use_errors:\n  - {id: UE-1, task: stop, use_error: late, guard: a key, hazards: [HAZ-1], controls: [RC-1]}\n' \
    >"$docs/usability.yaml"
# The tagged test (written with printf: no line of this script is a tag itself).
tag='verifies:'
printf '// %s RC-1\nTEST(Limits, Trip) {}\n' "$tag" >"$repo/tests/a/test_a.cpp"
src=$(realpath "$repo/tests/a/test_a.cpp")
printf '{"kind": "ctestInfo", "tests": [{"name": "Limits.Trip", "command": ["/b/a_tests"]}]}\n' \
    >"$work/ctest.json"
printf '[{"directory": "/b", "file": "%s", "output": "CMakeFiles/a_tests.dir/test_a.cpp.o"}]\n' \
    "$src" >"$work/compile_commands.json"
junit() {
    printf '<testsuite>\n<testcase name="Limits.Trip" classname="Limits.Trip" status="%s">\n' "$1"
    printf '</testcase>\n</testsuite>\n'
}
cat >"$work/LastTest.log" <<'LOG'
Start testing: Dec 24 11:34 UTC
1/1 Test: Limits.Trip
Output:
----------------------------------------------------------
[       OK ] Limits.Trip (0 ms)
<end of output>
Test Passed.
End testing: Dec 24 11:34 UTC
LOG
run() {
    "$tool" trace --root "$repo" --ctest-json "$work/ctest.json" \
        --compile-commands "$work/compile_commands.json" --junit "$work/junit.xml" \
        --last-test-log "$work/LastTest.log" --out "$work/out/traceability.md" \
        >"$work/stdout" 2>"$work/stderr"
}

junit run >"$work/junit.xml"
run || fail "exit $? on a verified control: $(cat "$work/stderr")"
grep -q '^\*\*Check: passed\*\*' "$work/out/traceability.md" || fail "matrix: $(head "$work/out/traceability.md")"
grep -qF '| RC-1 A limit | implemented | `Limits.Trip` (tests/a/test_a.cpp:2) | passed |' \
    "$work/out/traceability.md" || fail "no row for RC-1's test"
grep -qF '1 hazards, 1 risk controls (1 implemented, 1 of them verified' "$work/stdout" ||
    fail "summary: $(cat "$work/stdout")"

junit fail >"$work/junit.xml"
set +e
run
rc=$?
set -e
[[ $rc -eq 1 ]] || fail "exit $rc on a failed test"
grep -qF 'tests/a/test_a.cpp:2 (Limits.Trip): failed in this run' "$work/stderr" ||
    fail "stderr: $(cat "$work/stderr")"
grep -q '^\*\*Check: FAILED\*\*' "$work/out/traceability.md" || fail "the matrix says passed"

rm "$work/LastTest.log"
set +e
run
rc=$?
set -e
[[ $rc -eq 2 ]] || fail "exit $rc without LastTest.log"
echo "PASS"
