#!/usr/bin/env bash
# The project's main job (README "Quick start"): installs the Debian packages, builds, and runs
# the paper's Fig. 7 "opposite direction" formation scenario with world and robot agents as
# separate processes over loopback Cyclone DDS. Prints the run's metrics; the run folder (metrics,
# trajectories, plots, per-process logs) lands in runs/formation_opposite/.
# Usage: tools/run_demo.sh [CONFIG] [extra `swarm run` options, e.g. --episodes 5]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
config=${1:-$root/configs/scenarios/formation_opposite.yaml}
shift || true
out=$root/runs/$(basename "$config" .yaml)

BNL_TARGETS="swarm swarm-world swarm-agent" bash "$root/tools/build.sh"
rm -rf "$out"
"$root/build/bin/swarm" run "$config" --out "$out" --transport dds --policy consensus "$@"
echo
echo "metrics ($out/metrics.json):"
cat "$out/metrics.json"
echo
echo "trajectory plot: $out/plots/trajectories.png"
