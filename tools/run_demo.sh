#!/usr/bin/env bash
# The project's main job (README "Quick start"): installs the Debian packages, builds, and on the
# paper's Fig. 7 "opposite direction" scenario, with the world, every robot agent and the
# learner as separate processes over loopback Cyclone DDS:
#   1. evaluates the shipped BNL-IDS policy (models/bnl_ids_formation.ckpt) and the consensus,
#      scripted and ORCA baselines on the same held-out episodes;
#   2. trains a BNL-IDS policy briefly from scratch (the three Fig. 7 patterns mixed), then
#      evaluates it on the same episodes;
#   3. prints one table of all of them (swarm report) and the paths of the plots.
# About 5 minutes on 2 cores after the build. Every run folder (metrics.json, episodes.csv,
# trajectories.csv, plots/, logs/, checkpoints/) lands in runs/demo/.
# Usage: tools/run_demo.sh [--train-episodes N] [--eval-episodes N] [--scenario CONFIG]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scenario=$root/configs/scenarios/formation_opposite.yaml
train_episodes=600
eval_episodes=50
eval_seed=1001  # the shipped policy and the demo training never saw it
while [[ $# -gt 0 ]]; do
  case "$1" in
    --train-episodes) train_episodes="$2"; shift 2 ;;
    --eval-episodes) eval_episodes="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "run_demo.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

BNL_TARGETS="swarm swarm-world swarm-agent swarm-learner" bash "$root/tools/build.sh"
swarm=$root/build/bin/swarm
out=$root/runs/demo
rm -rf "$out"
mkdir -p "$out"
common=(--transport dds --seed "$eval_seed" --episodes "$eval_episodes" --progress off)

echo "== 1/3: the shipped policy and the baselines, $eval_episodes held-out episodes each"
"$swarm" eval "$scenario" --checkpoint "$root/models/bnl_ids_formation.ckpt" \
  --out "$out/shipped_bnl-ids" "${common[@]}"
for policy in consensus scripted orca; do
  "$swarm" run "$scenario" --policy "$policy" --out "$out/$policy" "${common[@]}"
done

echo "== 2/3: training BNL-IDS from scratch, $train_episodes episodes (world + 4 agents + learner)"
"$swarm" run "$root/configs/experiments/formation_learn.yaml" --episodes "$train_episodes" \
  --out "$out/train" --transport dds --progress auto
"$swarm" eval "$scenario" --checkpoint "$out/train/checkpoints/policy.ckpt" \
  --out "$out/trained_bnl-ids" "${common[@]}"

echo "== 3/3: results on $(basename "$scenario" .yaml), seed $eval_seed"
# The table of `swarm report` (orchestrator/run_comparison.hpp), rows named by their folders.
rows=(consensus scripted orca shipped_bnl-ids trained_bnl-ids)
(cd "$out" && "$swarm" report "${rows[@]}")
echo
echo "plots:"
for r in "${rows[@]}"; do
  echo "  $out/$r/plots/trajectories.png"
done
echo "  $out/train/plots/training_curves.png"
