#!/usr/bin/env bash
# The continuous-control comparison (paper §VII-C, Fig. 6; docs/results/control.md), end to end:
#   1. DDPG and BDDPG (bnl-bench control, one configuration for both) on Pendulum-v1,
#      SparsePendulum-v1, MoreSparsePendulum-v1 and HalfCheetah-v4, SEEDS seeds each (0 ..),
#      with BDDPG's default critic draw (issue 19's protocol, docs/results/control.md);
#   2. the Fig. 6 plot and a Markdown table with per-seed paired comparisons
#      (tools/plot_control.py -> OUT/fig6.png, OUT/summary.md).
#
# Usage: tools/run_control_comparison.sh [--quick] [--out DIR] [--seeds N] [--threads N]
#          [--pendulum-steps N] [--sparse-steps N] [--cheetah-steps N] [--envs "Pendulum-v1 ..."]
#   --quick           2 seeds, 5000 steps on every env (a few minutes; shows the pipeline, not
#                     trained policies)
#   --pendulum-steps  training steps per seed on Pendulum-v1 (default 50000)
#   --sparse-steps    on Sparse and MoreSparse Pendulum (default 1000000: below it nothing
#                     learns them; the noise and learning-rate schedules scale with the budget)
#   --cheetah-steps   training steps per seed on HalfCheetah-v4 (default 100000)
# Environment: BNL_BUILD_DIR (default build) holds bin/bnl-bench. Results go to --out (default
# out/control), one bnl-bench control folder per env and algorithm: OUT/<env>/<algo>/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/out/control"
seeds=5
threads=2
pendulum_steps=50000
sparse_steps=1000000
cheetah_steps=100000
envs="Pendulum-v1 SparsePendulum-v1 MoreSparsePendulum-v1 HalfCheetah-v4"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) seeds=2; pendulum_steps=5000; sparse_steps=5000; cheetah_steps=5000; shift ;;
    --out) out="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --pendulum-steps) pendulum_steps="$2"; shift 2 ;;
    --sparse-steps) sparse_steps="$2"; shift 2 ;;
    --cheetah-steps) cheetah_steps="$2"; shift 2 ;;
    --envs) envs="$2"; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run_control_comparison.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

build="${BNL_BUILD_DIR:-$root/build}"
bench="$build/bin/bnl-bench"
if [[ ! -x "$bench" ]]; then
  echo "run_control_comparison.sh: $bench is missing (build it: tools/build.sh)" >&2
  exit 1
fi

mkdir -p "$out"
for env in $envs; do
  case "$env" in
    HalfCheetah-*) steps=$cheetah_steps ;;
    *SparsePendulum-*) steps=$sparse_steps ;;
    *) steps=$pendulum_steps ;;
  esac
  eval_interval=$((steps / 25 > 2000 ? steps / 25 : 2000))
  for algo in ddpg bddpg; do
    echo "== $algo on $env: $seeds seeds x $steps steps"
    "$bench" control --env "$env" --algo "$algo" --seeds "$seeds" --steps "$steps" \
      --threads "$threads" --eval-interval "$eval_interval" --out "$out/$env/$algo"
  done
done

/usr/bin/python3 "$root/tools/plot_control.py" "$out"
