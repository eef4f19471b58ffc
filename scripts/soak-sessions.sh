#!/usr/bin/env bash
# soak-sessions.sh [N] [CLI]: runs N default paced sessions (`session run --realtime`, the
# paper exercise, the approach on) into a fresh database and prints, for each, its final
# state, the number of control-loop stalls (gaps over safety.stall_warning) and the longest
# gap between two torque commands. Exits 1 unless every session completed.
#   scripts/soak-sessions.sh 10                      # on an idle machine
#   (make -C build -j1 >/dev/null &) ; scripts/soak-sessions.sh 10   # with a compile job busy
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
n=${1:-10}
cli=${2:-"$root/build/app/cli/exorehab-cli"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_DATA_HOME="$work/data"
db="$work/soak.sqlite"
"$cli" subject add --db "$db" --code SOAK --sex F --birth-year 1960 --mass 72 --height 1.69 \
    >/dev/null
completed=0
printf '%-4s %-8s %-12s %7s %15s %10s\n' run session final_state stalls longest_gap_ms wall_s
for i in $(seq 1 "$n"); do
    start=$(date +%s.%N)
    "$cli" session run --db "$db" --subject SOAK --realtime >"$work/out.txt" 2>"$work/err.txt" ||
        true
    wall=$(python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$(date +%s.%N)")
    id=$("$cli" session list --db "$db" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)[-1]["id"])')
    "$cli" session show --db "$db" --id "$id" --json >"$work/show.json"
    python3 - "$work/show.json" "$i" "$wall" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
gap = (s.get("timing") or {}).get("control_gap") or {}
print(f'{sys.argv[2]:<4} {s["id"]:<8} {s["status"]:<12} {gap.get("stalls", "-"):>7} '
      f'{gap.get("longest_gap_ms", float("nan")):>15.1f} {float(sys.argv[3]):>10.1f}')
PY
    status=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["status"])' "$work/show.json")
    [ "$status" = completed ] && completed=$((completed + 1))
done
echo "$completed of $n completed"
[ "$completed" -eq "$n" ]
