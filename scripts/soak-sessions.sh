#!/usr/bin/env bash
# soak-sessions.sh [N] [CLI]: runs N default paced sessions (`session run --realtime`, the
# paper exercise, the approach on) into a fresh database and prints, for each, its final
# state, the number of control-loop stalls (gaps over safety.stall_warning), the longest
# gap between two torque commands and the start's sag: the largest |q_des - q| of either joint
# from the enable to the exercise's start (t < 0 in the log), in degrees. Exits 1 unless every
# session completed with a sag of at most 2 degrees.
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
sagged=0
printf '%-4s %-8s %-12s %7s %15s %10s %8s\n' run session final_state stalls longest_gap_ms wall_s sag_deg
for i in $(seq 1 "$n"); do
    start=$(date +%s.%N)
    "$cli" session run --db "$db" --subject SOAK --realtime >"$work/out.txt" 2>"$work/err.txt" ||
        true
    wall=$(python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$(date +%s.%N)")
    id=$("$cli" session list --db "$db" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)[-1]["id"])')
    "$cli" session show --db "$db" --id "$id" --json >"$work/show.json"
    "$cli" session export --db "$db" --id "$id" --csv "$work/log.csv" >/dev/null
    python3 - "$work/show.json" "$i" "$wall" "$work/log.csv" >"$work/line.txt" <<'PY'
import csv, json, math, sys
s = json.load(open(sys.argv[1]))
gap = (s.get("timing") or {}).get("control_gap") or {}
sag = 0.0
with open(sys.argv[4]) as f:
    rows = csv.DictReader(line for line in f if not line.startswith("#"))
    for r in rows:
        if float(r["t"]) >= 0.0:
            break
        for j in ("1", "2"):
            sag = max(sag, abs(float(r["q_des_" + j]) - float(r["q_" + j])))
print(f'{sys.argv[2]:<4} {s["id"]:<8} {s["status"]:<12} {gap.get("stalls", "-"):>7} '
      f'{gap.get("longest_gap_ms", float("nan")):>15.1f} {float(sys.argv[3]):>10.1f} '
      f'{math.degrees(sag):>8.2f}')
PY
    cat "$work/line.txt"
    sag=$(awk '{print $NF}' "$work/line.txt")
    python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) <= 2.0 else 1)' "$sag" || sagged=$((sagged + 1))
    status=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["status"])' "$work/show.json")
    [ "$status" = completed ] && completed=$((completed + 1))
done
echo "$completed of $n completed; $sagged started with a sag over 2 degrees"
[ "$completed" -eq "$n" ] && [ "$sagged" -eq 0 ]
