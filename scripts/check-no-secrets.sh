#!/usr/bin/env bash
# After the whole test run: no password a test typed (tests/support/test_passwords.txt) and no
# Argon2id hash may appear in what the run wrote: every test's output (ctest's LastTest.log)
# and every log, CSV, JSON, YAML and text file under the build tree's tests.
# (A test's own copies of secrets, to grep for, are named *.pw or *.secret, and not read.)
#   scripts/check-no-secrets.sh [BUILD_DIR]     (default: build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build}
list=tests/support/test_passwords.txt
if [[ ! -d $build/tests ]]; then
    echo "check-no-secrets: '$build/tests' does not exist: build and run the tests first" >&2
    exit 2
fi
mapfile -t outputs < <(find "$build/tests" "$build/Testing" -type f \
    \( -name '*.log' -o -name '*.csv' -o -name '*.json' -o -name '*.yaml' -o -name '*.txt' \
       -o -name '*.out' -o -name '*.err' \) 2>/dev/null)
patterns=$(mktemp)
trap 'rm -f "$patterns"' EXIT
grep -v '^#' "$list" | grep -v '^$' >"$patterns"
echo '$argon2id$' >>"$patterns"
if ((${#outputs[@]} == 0)); then
    echo "check-no-secrets: no outputs under $build: run the tests first" >&2
    exit 2
fi
if hits=$(grep -F -n -f "$patterns" -- "${outputs[@]}"); then
    echo "check-no-secrets: a password or a password hash appears in the test run's outputs:" >&2
    echo "$hits" | cut -c1-200 | head -20 >&2
    exit 1
fi
echo "check-no-secrets: $(wc -l <"$patterns") patterns, ${#outputs[@]} output files: none found"
