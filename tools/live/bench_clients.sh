#!/usr/bin/env bash
# Figures, not a test: the wall-mode control loop's latency (JointState -> JointCommand, p50 /
# p99 / max, and deadline misses, from imp_run --json) without imp_live, and with imp_live and 0
# or 4 Foxglove clients subscribed to every topic (tests/live_interop/subscribe_all.js), ROUNDS
# runs each (default 2). Run after tools/build.sh and tools/install_deps.sh.
#
#   tools/live/bench_clients.sh [ROUNDS] [VENDOR]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="$root/build/bin"
rounds="${1:-2}"
vendor="${2:-fastdds}"
logs="$(mktemp -d)"
port=18765
for round in $(seq "$rounds"); do
  for clients in none 0 4; do
    pids=()
    live=(--live --live-port "$port")
    if [ "$clients" = none ]; then live=(); clients=0; label="no imp_live"; else label="imp_live, $clients clients"; fi
    for i in $(seq "$clients"); do
      node "$root/tests/live_interop/subscribe_all.js" "ws://127.0.0.1:$port" 60 \
        >"$logs/client_$i.log" 2>&1 &
      pids+=($!)
    done
    line=$("$bin/imp_run" --law pd --clock wall --vendor "$vendor" --domain 152 --logs "$logs" \
      "${live[@]}" --json 2>"$logs/run.log" | grep -E '^\{' |
      sed -E 's/^\{.*"deadline_missed":([0-9]+),"latency_p50_us":([0-9.]+),"latency_p99_us":([0-9.]+),"latency_max_us":([0-9.]+).*/deadline misses \1, latency p50 \2 us, p99 \3 us, max \4 us/')
    received=""
    for pid in "${pids[@]}"; do wait "$pid" || true; done
    for i in $(seq "$clients"); do received+=" $(tail -1 "$logs/client_$i.log" | awk '{print $2}')"; done
    echo "round $round, $vendor, $label: $line${received:+; messages per client:$received}"
    if [ ${#live[@]} -gt 0 ]; then
      grep -h "dropped" "$logs"/pd_live.log | tail -1 | sed 's/^.*imp_live: /  imp_live: /'
    fi
    rm -f "$logs"/pd_live.log
  done
done
rm -rf "$logs"
