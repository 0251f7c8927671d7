#!/usr/bin/env bash
# The system's wall loop beside the middleware's own floor (docs/qos.md, "The floor"): for each
# vendor, idle poll on and off, and rate (400 Hz, 1 kHz, 4 kHz), imp_dds_pingpong's raw round
# trip right before and after one wall run of the paper's experiment (PD) at that rate, and the
# ratio system loop / raw round trip for p50 and p99 (the raw figure: the better of the two, so
# that a stall during one of them does not flatter the system). Also misses per 1e5 cycles.
#   tools/loop_floor.sh [BIN] [RATES] [VENDORS]   (defaults: build/bin, "400 1000 4000", both)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/bin}"
rates="${2:-400 1000 4000}"
vendors="${3:-fastdds cyclone}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
config="$root/deploy/config/paper_experiment.yaml"
printf '%-8s %-5s %6s | %9s %9s | %9s %9s %9s | %6s %6s | %9s\n' vendor poll rate_hz \
  raw_p50 raw_p99 sys_p50 sys_p99 sys_max p50x p99x miss/1e5
for vendor in $vendors; do
  for poll in on off; do
    for rate in $rates; do
      h=$(python3 -c "print(1.0 / $rate)")
      # The configuration at this rate; below 2 ms Fast DDS 2.9 cannot time a deadline
      # (components/transport/fastdds/qos.cc), so the periodic deadline stays at >= 2 ms.
      periods=$(python3 -c "import math; print(max(2, math.ceil(0.002 * $rate - 1e-9)))")
      # The safety bounds counted in periods keep the times they have at the paper's 400 Hz
      # (missed_limit 4 = 10 ms, device_lost_periods 8 = 20 ms, ...): 4 periods at 4 kHz would be
      # 1 ms, and a single host pause of a millisecond would hold the arm.
      python3 - "$config" "$h" > "$work/config.yaml" <<'PY'
import math, re, sys
text, h = open(sys.argv[1]).read(), float(sys.argv[2])
scale = 0.0025 / h
text = re.sub(r"^(\s*h_s:\s*)[0-9.eE+-]+", lambda m: f"{m.group(1)}{h}", text, flags=re.M)
for key in ("max_age_periods", "event_limit", "missed_limit", "device_lost_periods"):
    def scaled(m):
        value = float(m.group(2)) * scale
        return m.group(1) + (f"{value:.1f}" if "." in m.group(2) else str(math.ceil(value)))
    text = re.sub(rf"^(\s*{key}:\s*)([0-9.]+)", scaled, text, flags=re.M)
print(text, end="")
PY
      lease=$(python3 -c "import math; print(math.ceil(10 * 0.0025 * $rate))")  # 25 ms
      sed -E "s/deadline_periods: 2,/deadline_periods: $periods,/; s/lease_periods: 10,/lease_periods: $lease,/" \
        "$root/deploy/config/qos.yaml" > "$work/qos.yaml"
      raw() {
        "$bin/imp_dds_pingpong" --vendor "$vendor" --rate "$rate" --seconds 10 \
          --idle-poll "$poll" --domain 148
      }
      before=$(raw)
      system=$("$bin/imp_run" --law pd --clock wall --vendor "$vendor" --config "$work/config.yaml" \
        --qos "$work/qos.yaml" --idle-poll "$poll" --domain 147 --logs "$work" --json 2>/dev/null \
        | grep '^{' || echo '{}')
      after=$(raw)
      python3 - "$vendor" "$poll" "$rate" "$before" "$after" "$system" <<'PY'
import json, sys
vendor, poll, rate = sys.argv[1:4]
a, b, s = (json.loads(t) for t in sys.argv[4:7])
raw50 = min(a["rtt_p50_us"], b["rtt_p50_us"])
raw99 = min(a["rtt_p99_us"], b["rtt_p99_us"])
if "latency_p50_us" not in s:
    print(f"{vendor:8} {poll:5} {rate:>6} | {raw50:9.0f} {raw99:9.0f} | the system's run failed")
    sys.exit(0)
cycles = max(1, s.get("expected", 0))
miss = 1e5 * s["deadline_missed"] / cycles
print(f"{vendor:8} {poll:5} {rate:>6} | {raw50:9.0f} {raw99:9.0f} | {s['latency_p50_us']:9.0f} "
      f"{s['latency_p99_us']:9.0f} {s['latency_max_us']:9.0f} | {s['latency_p50_us'] / raw50:6.2f} "
      f"{s['latency_p99_us'] / raw99:6.2f} | {miss:9.0f}")
PY
    done
  done
done
