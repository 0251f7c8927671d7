#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, and runs the paper's experiment (§4) as
# the distributed system — plant, force_sensor, joint_io, trajectory_generator and
# impedance_controller as separate processes over DDS, lockstep time — for the three laws,
# printing the comparison table and one JSON line per run. Every topic is recorded to MCAP
# (imp_record), and the recordings are turned into the paper's figures and table (imp_report).
# Arguments go to imp_run, e.g.: --clock wall, --vendor cyclone,
# --vendors plant=cyclone,force_sensor=cyclone, --profile ideal, --law tanhd.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/tools/install_deps.sh"
bash "$root/tools/build.sh" "$root/build" >/dev/null
out="$root/out/$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out/recording"
"$root/build/bin/imp_run" --json --logs "$out" --record "$out/recording/paper.mcap" "$@"
"$root/build/bin/imp_report" --out "$out/report" "$out/recording"
echo "process logs in $out"
echo "recordings in $out/recording (imp_mcap info FILE; imp_replay --input FILE)"
echo "report in $out/report/report.md and report.html (figures fig2_xy.png ... fig6_index.png)"
