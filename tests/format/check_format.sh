#!/usr/bin/env bash
# check_format.sh ROOT: fails when a tracked C++ file differs from the tree's .clang-format.
set -uo pipefail
root=$1
cd "$root" || exit 1
if ! command -v clang-format-14 >/dev/null 2>&1; then
    echo "clang-format-14 is not installed (scripts/install-deps.sh installs it)"
    exit 1
fi
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    echo "SKIP: not a git checkout, no list of tracked files"
    exit 0
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.hpp' '*.cc')
existing=()
for f in "${files[@]}"; do [ -f "$f" ] && existing+=("$f"); done
# One clang-format run over every file; each file that differs is named in its errors.
mapfile -t bad < <(clang-format-14 --dry-run --Werror "${existing[@]}" 2>&1 |
    grep -oE '^[^:]+:[0-9]+:[0-9]+: (error|warning):' | cut -d: -f1 | sort -u)
if [ ${#bad[@]} -gt 0 ]; then
    echo "FAIL: ${#bad[@]} file(s) differ from .clang-format; fix with: clang-format-14 -i FILE"
    printf '  %s\n' "${bad[@]}"
    exit 1
fi
echo "PASS: ${#files[@]} C++ files match .clang-format"
