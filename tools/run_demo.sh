#!/usr/bin/env bash
# The project's main job (README "Quick start"): installs the Debian packages, builds, and runs
# the paper's Fig. 7 "opposite direction" formation scenario with the world and every robot agent
# as separate processes over loopback Cyclone DDS, once with the plain consensus controller
# (Eq. 13, no correction) and once with the scripted avoidance correction (Eq. 14). Prints both
# runs' metrics side by side; each run folder (metrics.json, trajectories.csv, episodes.csv,
# plots/trajectories.png, logs/) lands in runs/<scenario>_<policy>/.
# Usage: tools/run_demo.sh [CONFIG] [extra `swarm run` options, e.g. --episodes 10 --seed 3]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
config=${1:-$root/configs/scenarios/formation_opposite.yaml}
shift || true
name=$(basename "$config" .yaml)

BNL_TARGETS="swarm swarm-world swarm-agent" bash "$root/tools/build.sh"

runs=()
for policy in consensus scripted; do
  out=$root/runs/${name}_${policy}
  rm -rf "$out"
  "$root/build/bin/swarm" run "$config" --out "$out" --transport dds --policy "$policy" "$@"
  runs+=("$out")
done

/usr/bin/python3 - "${runs[@]}" <<'PY'
import json, sys
keys = ["episodes", "success_rate", "collision_rate", "timeout_rate", "mean_time_to_goal_s",
        "mean_formation_error_m", "min_separation_m", "ticks", "ticks_per_second", "processes"]
runs = [(p.rsplit("_", 1)[-1], json.load(open(p + "/metrics.json"))) for p in sys.argv[1:]]
print("\n%-24s" % "metric" + "".join("%14s" % name for name, _ in runs))
for k in keys:
    cells = []
    for _, m in runs:
        v = m.get(k)
        cells.append("%14s" % ("-" if v is None else (("%.3f" % v) if isinstance(v, float) else v)))
    print("%-24s" % k + "".join(cells))
for p in sys.argv[1:]:
    print("plot:", p + "/plots/trajectories.png")
PY
