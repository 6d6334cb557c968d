#!/usr/bin/env bash
# The paper's Fig. 5 (§VII-B): the discrete MDP tasks with heteroscedastic reward noise
# (variance 0.1 |r|), every method on the same seeds and the same step budget, one
# `bnl-bench mdp` run per task and method, then one table (summary.md) and one figure (fig5.png).
#
# Usage: tools/run_mdp_comparison.sh --out DIR [--algos A,B,...] [--envs E:STEPS,...]
#                                    [--seeds N] [--threads N] [--quick]
#   --out DIR      results folder; runs go to DIR/<env>/<algo>/ (a run whose summary.json exists
#                  is kept, so an interrupted comparison continues where it stopped)
#   --algos        default bnl-ids,bnl-ts,boot-dqn,boot-ids,dqn (BNL-IDS, BDQN, BootDQN, BootIDS,
#                  and DQN as the reference)
#   --envs         task:steps pairs, default CartPole-v1:50000,Acrobot-v1:50000,
#                  MountainCar-v0:100000,LunarLander-v2:300000,DoorKey-5x5:100000
#   --seeds N      seeds 0..N-1 (default 5, as the paper)
#   --threads N    seeds in parallel (default 2)
#   --quick        2 seeds and a tenth of each budget (minutes; not the paper's numbers)
# Environment: BNL_BUILD_DIR (default: build in the repository).
# Exit status: 0 done, 1 a run or the report failed, 2 bad arguments.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BNL_BUILD_DIR:-$root/build}"
algos="bnl-ids,bnl-ts,boot-dqn,boot-ids,dqn"
envs="CartPole-v1:50000,Acrobot-v1:50000,MountainCar-v0:100000,LunarLander-v2:300000,DoorKey-5x5:100000"
seeds=5
threads=2
quick=0
out=""
bad() { echo "run_mdp_comparison.sh: $1 (see --help)" >&2; exit 2; }
positive() { [[ "$2" =~ ^[1-9][0-9]*$ ]] || bad "$1 needs a positive integer, got '$2'"; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --out|--algos|--envs|--seeds|--threads)
      [[ $# -ge 2 && -n "$2" ]] || bad "$1 needs a value"
      case "$1" in
        --out) out="$2" ;;
        --algos) algos="$2" ;;
        --envs) envs="$2" ;;
        --seeds) positive "$1" "$2"; seeds="$2" ;;
        --threads) positive "$1" "$2"; threads="$2" ;;
      esac
      shift 2 ;;
    --quick) quick=1; shift ;;
    *) bad "unknown argument '$1'" ;;
  esac
done
[[ -n "$out" ]] || bad "--out is required"
bench="$build/bin/bnl-bench"
[[ -x "$bench" ]] || bad "no $bench; build first (tools/build.sh)"
[[ $quick -eq 1 ]] && seeds=2

IFS=, read -r -a algo_list <<<"$algos"
IFS=, read -r -a env_list <<<"$envs"
for spec in "${env_list[@]}"; do
  [[ "$spec" == *:* ]] || bad "--envs takes task:steps pairs, got '$spec'"
  positive "--envs steps" "${spec##*:}"
done
mkdir -p "$out"

total=$(( ${#algo_list[@]} * ${#env_list[@]} ))
done_runs=0
for spec in "${env_list[@]}"; do
  env="${spec%%:*}"
  steps="${spec##*:}"
  [[ $quick -eq 1 ]] && steps=$(( steps / 10 ))
  # Five evaluations at least; every 5000 steps on the full budgets.
  eval_interval=$(( steps / 5 < 5000 ? steps / 5 : 5000 ))
  (( eval_interval > 0 )) || bad "$env: $steps steps are too few for five evaluations"
  for algo in "${algo_list[@]}"; do
    done_runs=$(( done_runs + 1 ))
    dir="$out/$env/$algo"
    if [[ -f "$dir/summary.json" ]]; then
      echo "[$done_runs/$total] $env $algo: kept (summary.json exists)"
      continue
    fi
    rm -rf "$dir"
    mkdir -p "$out/$env"
    echo "[$done_runs/$total] $env $algo: $seeds seeds x $steps steps (log: $dir.log)"
    started=$(date +%s)
    if ! "$bench" mdp --env "$env" --algo "$algo" --seeds "$seeds" --steps "$steps" \
        --eval-interval "$eval_interval" --threads "$threads" --reward-noise --progress off --out "$dir" >"$dir.log" 2>&1; then
      tail -n 5 "$dir.log" >&2
      echo "run_mdp_comparison.sh: $env $algo failed" >&2
      exit 1
    fi
    echo "    done in $(( $(date +%s) - started )) s"
  done
done
/usr/bin/python3 "$root/tools/mdp_comparison_report.py" "$out" --algos "$algos" \
  --envs "$(printf '%s\n' "${env_list[@]}" | sed 's/:.*//' | paste -sd,)"
