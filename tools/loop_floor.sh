#!/usr/bin/env bash
# The system's wall loop beside the middleware's own floor (docs/qos.md, "The floor"): for each
# vendor, idle poll on and off, and rate (400 Hz, 1 kHz, 4 kHz), imp_dds_pingpong's raw round
# trip right before and after one wall run of the paper's experiment (PD) at that rate, and the
# ratio system loop / raw round trip for p50 and p99 (the raw figure: the better of the two, so
# that a stall during one of them does not flatter the system). Also misses per 1e5 cycles; of
# those the ones the stall probe's host pauses do not explain (imp_run's misses_unexplained),
# and the explained ones whose pauses the probe spent queued by this kernel (misses_explained_
# queued: e.g. the 50 ms per second Linux keeps for normal tasks when real-time ones saturate a
# CPU); and the five processes' CPU time as a share of the machine's during the run.
# Then, per vendor and rate, one more run with imp_record taking every topic (idle poll on):
# what the recorder lost (sequence gaps) and dropped (its own queue), goal 0.
#   tools/loop_floor.sh [BIN] [RATES] [VENDORS]   (defaults: build/bin, "400 1000 4000", both)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/bin}"
rates="${2:-400 1000 4000}"
vendors="${3:-fastdds cyclone}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
config="$root/deploy/config/paper_experiment.yaml"
h_paper=$(python3 -c "import re,sys; print(re.search(r'^\s*h_s:\s*([0-9.eE+-]+)', open(sys.argv[1]).read(), re.M).group(1))" "$config")
# The configuration and QoS at `rate` into $work/config.yaml and $work/qos.yaml.
configure() {
  local rate=$1 h periods lease
  h=$(python3 -c "print(1.0 / $rate)")
  # Below 2 ms Fast DDS 2.9 cannot time a deadline (components/transport/fastdds/qos.cc), and
  # its writers' offered-deadline timer fires 1 ms early (docs/qos.md, "Deadlines"): the
  # periodic deadline is at least 2 ms and leaves a writer 1.5 periods after that 1 ms
  # (400 Hz: 2 periods = 5 ms as in the paper's file; 1 kHz: 3 ms, where 2 ms would fire after
  # one period; 4 kHz: 2 ms).
  periods=$(python3 -c "import math; h = 1 / $rate; print(max(2, math.ceil(max(0.002, 1.5 * h + 0.001) / h - 1e-9)))")
  # The safety bounds counted in periods keep the times they have at the paper's rate
  # (missed_limit 4 = 10 ms at 400 Hz, device_lost_periods 8 = 20 ms, ...): 4 periods at 4 kHz
  # would be 1 ms, and a single host pause of a millisecond would hold the arm.
  python3 - "$config" "$h" "$h_paper" > "$work/config.yaml" <<'PY'
import math, re, sys
text, h, h_paper = open(sys.argv[1]).read(), float(sys.argv[2]), float(sys.argv[3])
scale = h_paper / h
text = re.sub(r"^(\s*h_s:\s*)[0-9.eE+-]+", lambda m: f"{m.group(1)}{h}", text, flags=re.M)
for key in ("max_age_periods", "event_limit", "missed_limit", "device_lost_periods"):
    def scaled(m):
        value = float(m.group(2)) * scale
        return m.group(1) + (f"{value:.1f}" if "." in m.group(2) else str(math.ceil(value)))
    text = re.sub(rf"^(\s*{key}:\s*)([0-9.]+)", scaled, text, flags=re.M)
print(text, end="")
PY
  lease=$(python3 -c "import math; print(math.ceil(10 * $h_paper * $rate))")  # 10 paper periods
  sed -E "s/deadline_periods: 2,/deadline_periods: $periods,/; s/lease_periods: 10,/lease_periods: $lease,/" \
    "$root/deploy/config/qos.yaml" > "$work/qos.yaml"
}
# One wall run of the paper's experiment (PD) with the configuration made by configure; its
# JSON line on stdout ('{}' if it failed). Extra options after the first three.
system_run() {
  local vendor=$1 poll=$2
  shift 2
  "$bin/imp_run" --law pd --clock wall --vendor "$vendor" --config "$work/config.yaml" \
    --qos "$work/qos.yaml" --idle-poll "$poll" --domain 147 --logs "$work" --json "$@" 2>/dev/null \
    | grep '^{' || echo '{}'
}
printf '%-8s %-5s %6s | %9s %9s | %9s %9s %9s | %6s %6s | %9s %9s %9s | %5s\n' vendor poll rate_hz \
  raw_p50 raw_p99 sys_p50 sys_p99 sys_max p50x p99x miss/1e5 unexpl/1e5 queued/1e5 cpu%
for vendor in $vendors; do
  for poll in on off; do
    for rate in $rates; do
      configure "$rate"
      raw() {
        "$bin/imp_dds_pingpong" --vendor "$vendor" --rate "$rate" --seconds 10 \
          --idle-poll "$poll" --domain 148
      }
      before=$(raw)
      system=$(system_run "$vendor" "$poll")
      after=$(raw)
      python3 - "$vendor" "$poll" "$rate" "$before" "$after" "$system" "$(nproc)" <<'PY'
import json, sys
vendor, poll, rate = sys.argv[1:4]
cpus = int(sys.argv[7])
a, b, s = (json.loads(t) for t in sys.argv[4:7])
raw50 = min(a["rtt_p50_us"], b["rtt_p50_us"])
raw99 = min(a["rtt_p99_us"], b["rtt_p99_us"])
if "latency_p50_us" not in s:
    print(f"{vendor:8} {poll:5} {rate:>6} | {raw50:9.0f} {raw99:9.0f} | the system's run failed")
    sys.exit(0)
cycles = max(1, s.get("expected", 0))
miss = 1e5 * s["deadline_missed"] / cycles
# Not explained by a host pause, and those without a time (a timeline not written) with them.
unexplained = 1e5 * (s.get("misses_unexplained", 0) + s.get("misses_untimed", 0)) / cycles
queued = 1e5 * s.get("misses_explained_queued", 0) / cycles
names = ("plant", "force_sensor", "joint_io", "trajectory_generator", "impedance_controller")
run_s = cycles / s["steps_per_s"] if s.get("steps_per_s") else float("nan")
cpu = 100 * sum(s.get(n + "_cpu_s", 0) for n in names) / (run_s * cpus)
print(f"{vendor:8} {poll:5} {rate:>6} | {raw50:9.0f} {raw99:9.0f} | {s['latency_p50_us']:9.0f} "
      f"{s['latency_p99_us']:9.0f} {s['latency_max_us']:9.0f} | {s['latency_p50_us'] / raw50:6.2f} "
      f"{s['latency_p99_us'] / raw99:6.2f} | {miss:9.0f} {unexplained:9.0f} {queued:9.0f} | {cpu:5.0f}")
PY
    done
  done
done
echo "recorder (idle poll on), every topic: messages, lost (sequence gaps), dropped (own queue)"
for vendor in $vendors; do
  for rate in $rates; do
    configure "$rate"
    rm -f "$work/pd_recorder.log"
    system_run "$vendor" on --record "$work/record.mcap" --record-compression lz4 >/dev/null
    total=$(grep -E 'total [0-9]+ messages' "$work/pd_recorder.log" 2>/dev/null | tail -1 |
      sed -E 's/.*total ([0-9]+) messages, .*, lost ([0-9]+), dropped by the recorder ([0-9]+).*/\1 messages, lost \2, dropped \3/')
    printf '%-8s %6s Hz: %s\n' "$vendor" "$rate" "${total:-no recorder summary: the recorded run failed}"
    rm -f "$work"/record*.mcap
  done
done
