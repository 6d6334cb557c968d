#!/usr/bin/env bash
# The learned-formation experiment (paper §VII-D, Fig. 7; docs/results/formation.md), end to end:
#   1. trains BNL-IDS, BNL-TS and DQN over DDS (world + 4 agents + learner as processes) on the
#      three Fig. 7 patterns mixed (configs/experiments/formation_learn.yaml), SEEDS seeds each;
#   2. evaluates every trained policy with `swarm eval` over DDS on each Fig. 7 pattern, on
#      EVAL_EPISODES episodes of a seed no training run used, and the shipped policy and the
#      consensus, scripted and ORCA baselines on the same episodes;
#   3. plots the training curves and writes the evaluation table (tools/plot_formation.py) and
#      Fig. 7-style trajectory plots of the shipped policy (else BNL-IDS of the first seed).
#
# Usage: tools/run_formation_experiment.sh [--quick] [--out DIR] [--seeds "1 2 3"]
#          [--episodes N] [--eval-episodes N] [--eval-seed N] [--algos "bnl-ids bnl-ts dqn"]
#          [--transport dds|inproc] [--stage all|train|eval] [--shipped CKPT]
#   --quick   1 seed, 300 episodes, 20 evaluation episodes (a few minutes; shows the pipeline,
#             not a trained policy)
#   --stage   train: only step 1; eval: only steps 2-3, on the policies step 1 left in --out
#   --shipped a policy checkpoint evaluated beside them as "shipped" (default
#             models/bnl_ids_formation.ckpt; skipped when the file does not exist)
# Environment: BNL_BUILD_DIR (default build). Run from anywhere; results go to --out
# (default out/formation).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/out/formation"
seeds="1 2 3"
episodes=2000
eval_episodes=200
eval_seed=1001
algos="bnl-ids bnl-ts dqn"
transport=dds
stage=all
shipped="$root/models/bnl_ids_formation.ckpt"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) seeds="1"; episodes=300; eval_episodes=20; shift ;;
    --out) out="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --episodes) episodes="$2"; shift 2 ;;
    --eval-episodes) eval_episodes="$2"; shift 2 ;;
    --eval-seed) eval_seed="$2"; shift 2 ;;
    --algos) algos="$2"; shift 2 ;;
    --transport) transport="$2"; shift 2 ;;
    --stage) stage="$2"; shift 2 ;;
    --shipped) shipped="$2"; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "run_formation_experiment.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$stage" in all|train|eval) ;; *)
  echo "run_formation_experiment.sh: --stage must be all, train or eval, not '$stage'" >&2; exit 2 ;;
esac
for s in $seeds; do
  if [[ "$s" == "$eval_seed" ]]; then
    echo "run_formation_experiment.sh: the evaluation seed $eval_seed is also a training seed" >&2
    exit 2
  fi
done

build="${BNL_BUILD_DIR:-$root/build}"
swarm="$build/bin/swarm"
if [[ ! -x "$swarm" || ! -x "$build/bin/swarm-learner" ]]; then
  BNL_BUILD_DIR="$build" BNL_TARGETS="swarm swarm-world swarm-agent swarm-learner" \
    bash "$root/tools/build.sh"
fi
mkdir -p "$out"

for algo in $algos; do
  [[ "$stage" == eval ]] && break
  for seed in $seeds; do
    dir="$out/train/${algo}_seed$seed"
    rm -rf "$dir"
    echo "== training $algo, seed $seed, $episodes episodes ($transport)"
    "$swarm" run "$root/configs/experiments/formation_learn.yaml" --policy "$algo" --seed "$seed" \
      --episodes "$episodes" --transport "$transport" --out "$dir"
  done
done
[[ "$stage" == train ]] && exit 0

for pattern in opposite side spread; do
  scenario="$root/configs/scenarios/formation_$pattern.yaml"
  for policy in consensus scripted orca; do
    dir="$out/eval/$pattern/$policy"
    rm -rf "$dir"
    echo "== $pattern: $policy"
    "$swarm" run "$scenario" --policy "$policy" --seed "$eval_seed" --episodes "$eval_episodes" \
      --transport "$transport" --out "$dir"
  done
  if [[ -f "$shipped" ]]; then
    dir="$out/eval/$pattern/shipped"
    rm -rf "$dir"
    echo "== $pattern: the shipped policy $shipped"
    "$swarm" eval "$scenario" --checkpoint "$shipped" --seed "$eval_seed" \
      --episodes "$eval_episodes" --transport "$transport" --out "$dir"
  fi
  for algo in $algos; do
    for seed in $seeds; do
      dir="$out/eval/$pattern/${algo}_seed$seed"
      rm -rf "$dir"
      echo "== $pattern: $algo trained with seed $seed"
      "$swarm" eval "$scenario" --checkpoint "$out/train/${algo}_seed$seed/checkpoints/policy.ckpt" \
        --seed "$eval_seed" --episodes "$eval_episodes" --transport "$transport" --out "$dir"
    done
  done
done

/usr/bin/python3 "$root/tools/plot_formation.py" "$out"
first_seed="${seeds%% *}"
for pattern in opposite side spread; do
  run="$out/eval/$pattern/shipped"
  [[ -d "$run" ]] || run="$out/eval/$pattern/bnl-ids_seed$first_seed"
  if [[ -d "$run" ]]; then
    /usr/bin/python3 "$root/tools/plot_trajectories.py" "$run" --episodes 3 \
      --out "$out/fig7_$pattern.png"
  fi
done
echo "results: $out/evaluation.md, $out/training_curves.png, $out/fig7_*.png"
