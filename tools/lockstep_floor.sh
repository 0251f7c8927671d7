#!/usr/bin/env bash
# Lockstep speed beside the middleware's own floor (docs/qos.md, "Lockstep: where the time
# goes"): per vendor, imp_dds_pingpong's round trip on that vendor's own API (no
# real-time priority and no idle poll, as the lockstep processes run; 2 kHz, so that every ping
# finds both processes waiting, as each hop of a lockstep step does), and three lockstep runs of
# the paper's experiment (PD). A lockstep step is HOPS one-way DDS deliveries in series (plant →
# joint_io → controller → joint_io → plant; the force sensor and the trajectory generator run
# beside that path), so no step can be shorter than HOPS × (raw round trip / 2): the floor.
#   tools/lockstep_floor.sh [BIN] [VENDORS]   (defaults: build/bin, both)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/bin}"
vendors="${2:-fastdds cyclone}"
hops=4
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf '%-8s | %9s %9s | %11s | %-23s | %7s\n' vendor raw_p50 raw_p99 floor_step/s \
  "system steps/s (3 runs)" "floor ×"
for vendor in $vendors; do
  raw=$("$bin/imp_dds_pingpong" --vendor "$vendor" --rate 2000 --seconds 5 --priority 0 \
    --idle-poll off --domain 148)
  runs=""
  for _ in 1 2 3; do
    steps=$("$bin/imp_run" --law pd --clock lockstep --vendor "$vendor" --domain 147 \
      --logs "$work" --json 2>/dev/null | grep '^{' || echo '{}')
    runs="$runs $(python3 -c 'import json,sys; print(round(json.loads(sys.argv[1]).get("steps_per_s", 0)))' "$steps")"
  done
  python3 - "$vendor" "$raw" "$hops" $runs <<'PY'
import json, sys
vendor, raw, hops = sys.argv[1], json.loads(sys.argv[2]), int(sys.argv[3])
runs = [int(r) for r in sys.argv[4:]]
floor = 1e6 / (hops * raw["rtt_p50_us"] / 2)
best = max(runs)
print(f"{vendor:8} | {raw['rtt_p50_us']:9.0f} {raw['rtt_p99_us']:9.0f} | {floor:11.0f} | "
      f"{' '.join(f'{r:7d}' for r in runs):23} | {floor / best if best else float('nan'):7.2f}")
PY
done
