#!/usr/bin/env bash
# After the whole test run: the risk file's traceability. Every risk control and safety
# requirement of docs/safety/ must have a test tagged with its id (`// verifies: RC-n`
# above the test) that passed in the ctest run that just happened; a tag naming an unknown
# id, or a tagged test that failed, fails the check; a tagged test skipped for a reason of
# the machine (no QEMU, no PostgreSQL) is "not run here" and fails it only when it leaves a
# control without a passing test. Writes build/safety/traceability.md.
#
# It reads that run's results: the JUnit file the README's test command writes
# (`ctest ... --output-junit safety/ctest-junit.xml`) and ctest's LastTest.log.
#   scripts/check-traceability.sh [BUILD_DIR]     (default: build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build}
tool=$build/tools/safety/exorehab-safety
junit=$build/safety/ctest-junit.xml
log=$build/Testing/Temporary/LastTest.log
if [[ ! -x $tool ]]; then
    echo "check-traceability: $tool is missing: build first (scripts/build.sh)" >&2
    exit 2
fi
if [[ ! -f $junit || ! -f $log ]]; then
    echo "check-traceability: no results in $build: run the README's test command first" \
        "(ctest --test-dir $build --output-on-failure --output-junit safety/ctest-junit.xml)" >&2
    exit 2
fi
mkdir -p "$build/safety"
# Every registered test with its command: which CTest test runs which tagged test. Even
# --show-only rewrites LastTest.log (as an empty run): the run's own is kept and put back.
cp -p "$log" "$build/safety/LastTest.log"
ctest --test-dir "$build" --show-only=json-v1 >"$build/safety/ctest-tests.json"
cp -p "$build/safety/LastTest.log" "$log"
revision=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
if ! git diff --quiet HEAD -- 2>/dev/null; then
    revision="$revision with uncommitted changes"
fi
exec "$tool" trace --root . --ctest-json "$build/safety/ctest-tests.json" \
    --compile-commands "$build/compile_commands.json" --junit "$junit" \
    --last-test-log "$build/safety/LastTest.log" --out "$build/safety/traceability.md" \
    --revision "$revision"
