#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, and runs the paper's experiment (§4) for
# the three laws on the simulated plant, printing the comparison table and one JSON line per run.
# Arguments are passed to imp_reproduce (e.g. --profile ideal, --law tanhd, --csv DIR).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/tools/install_deps.sh"
bash "$root/tools/build.sh" "$root/build" >/dev/null
out="$root/out/$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
"$root/build/sim/imp_reproduce" --json --csv "$out" "$@"
echo "time series written to $out"
