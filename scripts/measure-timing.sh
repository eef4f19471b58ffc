#!/usr/bin/env bash
# Real-time timing of the session loop against the bare loop, on this machine:
#   scripts/measure-timing.sh [SECONDS] [BACKEND...]   (default: 60 s, sim can-emulated)
# Each backend's session runs with --realtime right after a bare loop of the same
# length, so both see the same machine; prints period/latency p99 and max, overruns,
# and the ratio of the session's p99 wake-up latency to the bare loop's.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="$root/build/app/cli/exorehab-cli"
seconds=${1:-60}
shift || true
backends=("$@")
[ ${#backends[@]} -gt 0 ] || backends=(sim can-emulated)
out=$(mktemp -d)
# A measurement run: stalls of this machine must not end the session early (the longest
# gap still below the drives' own heartbeat timeout, which the CAN backends require).
printf 'safety:\n  max_control_gap: 0.035\n  max_missed_share: 0.99\n  watchdog_timeout: 10.0\n' >"$out/timing.yaml"
for backend in "${backends[@]}"; do
    "$cli" timing-baseline --duration "$seconds" --json "$out/base-$backend.json" >/dev/null
    "$cli" run --backend "$backend" --realtime --subject s2 --duration "$seconds" \
        --config "$out/timing.yaml" --json "$out/run-$backend.json" >/dev/null
    python3 - "$out/base-$backend.json" "$out/run-$backend.json" "$backend" <<'PY'
import json, sys
base, run, backend = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3]
b, r = base["timing"], run["timing"]
print(f"{backend}: session {run['final_state']}, {run['cycles']} cycles, {run['realtime_setup']}")
for name, t in (("bare loop", b), ("session  ", r)):
    print(f"  {name}: period p99 {t['period_us']['p99']:.1f} max {t['period_us']['max']:.1f} us;"
          f" wake-up latency mean {t['wakeup_latency_us']['mean']:.1f} p99 {t['wakeup_latency_us']['p99']:.1f}"
          f" max {t['wakeup_latency_us']['max']:.1f} us; overruns {t['overruns']}")
print(f"  session compute mean {r['compute_us']['mean']:.1f} p99 {r['compute_us']['p99']:.1f} max {r['compute_us']['max']:.1f} us")
ratio = r['wakeup_latency_us']['p99'] / max(b['wakeup_latency_us']['p99'], 1e-9)
print(f"  p99 wake-up latency ratio session / bare = {ratio:.2f} (target <= 1.5)")
PY
done
