#!/usr/bin/env bash
# Figures, not tests: one control cycle (Google Benchmark), lockstep steps per second of the
# whole system beside the middleware's floor, wall-mode loop latency JointState → JointCommand (p50/p99/max) per vendor, and
# CPU and peak RSS per process, recorder throughput and recording size, and this machine's own
# wake-up latency (imp_wake_probe), the floor under every deadline. Run after tools/build.sh.
# `tools/benchmark.sh security`: only the wall-mode runs with DDS Security off, sign and encrypt
# on both vendors (docs/security.md, "Figures").
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$root/build/bin"
logs="$(mktemp -d)"
mode="${1:-all}"
if [ "$mode" != all ] && [ "$mode" != security ]; then
  echo "usage: tools/benchmark.sh [security]" >&2
  exit 2
fi
# DDS Security (docs/security.md): off, sign (periodic streams signed, commands encrypted) and
# encrypt (everything encrypted), each with keys of its own; one run per clock of "$@" x vendor x
# protection.
security_runs() {
  for protection in sign encrypt; do
    "$root/deploy/imp_deploy" keys "$root/deploy/deployments/one_host.yaml" "$logs/keys_$protection" \
      --protection "$protection" >/dev/null
  done
  for clock in "$@"; do
    for vendor in fastdds cyclone; do
      for security in off sign encrypt; do
        echo "== $clock, $vendor, security $security"
        secure=()
        [ "$security" = off ] || secure=(--security "$logs/keys_$security")
        "$bin/imp_run" --law pd --clock "$clock" --vendor "$vendor" --domain 150 --logs "$logs" --json \
          "${secure[@]}" 2>&1 | grep -E 'imp_run: |^\{' | sed -E 's/^\{.*"deadline_missed":([0-9]+),"latency_p50_us":([0-9.]+),"latency_p99_us":([0-9.]+),"latency_max_us":([0-9.]+).*"steps_per_s":([0-9.]+).*/deadline misses \1, latency p50 \2 us, p99 \3 us, max \4 us, steps\/s \5/'
      done
    done
  done
}
if [ "$mode" = security ]; then
  security_runs wall
  rm -rf "$logs"
  exit 0
fi
"$bin/control_cycle_bench" --benchmark_min_time=0.2 2>/dev/null | grep -E '^(BM_|Benchmark)'
echo "== the design tool (issue 14): imp_design check's run time, sweep throughput on 1 and all cores"
TIMEFORMAT="imp_design check: %R s"
time "$bin/imp_design" check "$root/deploy/config/paper_experiment.yaml" >/dev/null
for threads in 1 "$(nproc)"; do
  "$bin/imp_design" sweep "$root/tools/design/studies/gains.yaml" --threads "$threads" --no-plot \
    --out "$logs/sweep_$threads" 2>/dev/null | grep -E "experiments/s"
done
echo "== lockstep steps/s beside the middleware's floor (tools/lockstep_floor.sh)"
bash "$root/tools/lockstep_floor.sh" "$bin"
echo "== the middleware's floor beside the system's loop (tools/loop_floor.sh)"
bash "$root/tools/loop_floor.sh" "$bin"
echo "== the platform: wake-up lateness of a SCHED_FIFO 99 thread, 10 s, idle poll off / on"
"$bin/imp_wake_probe" --seconds 10 --idle-poll off
"$bin/imp_wake_probe" --seconds 10 --idle-poll on
security_runs lockstep wall
echo "== recorder: messages/s without loss (record_bench), file size of the paper's experiment"
"$bin/record_bench" "$bin"
duration=$(grep -E '^\s*duration_s:' "$root/deploy/config/paper_experiment.yaml" | awk '{print $2}')
for compression in none zstd lz4; do
  file="$logs/paper_$compression.mcap"
  "$bin/imp_run" --law tanhd --domain 151 --logs "$logs" --record "$file" \
    --record-compression "$compression" >/dev/null 2>&1
  size=$(stat -c %s "$file")
  awk -v c="$compression" -v s="$size" -v d="$duration" 'BEGIN {
    printf "paper experiment (%s s, lockstep, 11 topics), %-4s: %8d bytes, %7.0f B per second of experiment\n", d, c, s, s / d }'
done
rm -rf "$logs"
