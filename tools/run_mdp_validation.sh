#!/usr/bin/env bash
# The validation protocol of docs/results/mdp.md ("Choosing the exploration settings"): every
# method's candidate settings on the validation seeds (1000, 1001) of CartPole-v1 (50 000 steps)
# and DoorKey-5x5 (100 000 steps), with the reward noise of Fig. 5; then one table and the chosen
# candidate per method (tools/mdp_validation_report.py). BNL-IDS, BNL-TS and DQN get 16 candidates
# each (16 x 2 tasks x 2 seeds runs); the bootstrapped baselines 4 each, for lack of time in the
# session that ran it (docs/results/mdp.md says so).
#
# Usage: tools/run_mdp_validation.sh --out DIR [--algos A,B,...] [--quick]
#   --out DIR   results folder; runs go to DIR/<env>/<algo>/<candidate>/ (a run whose
#               summary.json exists is kept, so an interrupted protocol continues)
#   --algos     default bnl-ids,bnl-ts,dqn,boot-dqn,boot-ids
#   --quick     a tenth of each budget, one seed (checks the script; not the protocol)
# Environment: BNL_BUILD_DIR (default: build in the repository).
# Exit status: 0 done, 1 a run or the report failed, 2 bad arguments.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BNL_BUILD_DIR:-$root/build}"
algos="bnl-ids,bnl-ts,dqn,boot-dqn,boot-ids"
quick=0
out=""
bad() { echo "run_mdp_validation.sh: $1 (see --help)" >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h|--help) sed -n '2,/^set -euo/p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; exit 0 ;;
    --out|--algos)
      [[ $# -ge 2 && -n "$2" ]] || bad "$1 needs a value"
      if [[ "$1" == --out ]]; then out="$2"; else algos="$2"; fi
      shift 2 ;;
    --quick) quick=1; shift ;;
    *) bad "unknown argument '$1'" ;;
  esac
done
[[ -n "$out" ]] || bad "--out is required"
bench="$build/bin/bnl-bench"
[[ -x "$bench" ]] || bad "no $bench; build first (tools/build.sh)"

# candidates ALGO: one line per candidate, "NAME OPTIONS...".
candidates() {
  case "$1" in
    bnl-ids)  # the issue's grid: p, lambda, the scale of zeta^2
      for p in 1 2; do for l in 0.1 0.3 1 3; do for s in unit noise-scaled; do
        echo "p${p}_l${l}_${s} --ids-p $p --ids-lambda $l --ids-scale $s"
      done; done; done ;;
    bnl-ts)  # decisions between draws (0: once per episode), the scale of the draws
      for t in 1 2 4 8 16 32 64 0; do for s in unit noise-scaled; do
        echo "t${t}_${s} --ts-interval $t --ts-scale $s"
      done; done ;;
    dqn)  # the epsilon schedule and the learning rate
      for f in 0.02 0.05 0.1 0.2; do for e in 0.01 0.05; do for lr in 1e-3 2e-3; do
        echo "f${f}_e${e}_lr${lr} --epsilon-anneal-fraction $f --epsilon-end $e --lr $lr"
      done; done; done ;;
    boot-dqn)  # ensemble size and learning rate (Bernoulli(0.5) masks)
      for k in 5 10; do for lr in 1e-3 2e-3; do
        echo "k${k}_lr${lr} --heads $k --lr $lr"
      done; done ;;
    boot-ids)  # the IDS lambda on the ensemble (p = 1, as BNL-IDS's choice), and its size
      for l in 0.1 0.3; do for k in 5 10; do
        echo "p1_l${l}_k${k} --ids-p 1 --ids-lambda $l --heads $k"
      done; done ;;
    *) bad "unknown algorithm '$1'" ;;
  esac
}

IFS=, read -r -a algo_list <<<"$algos"
for algo in "${algo_list[@]}"; do candidates "$algo" >/dev/null; done
seeds=2
envs=("CartPole-v1:50000" "DoorKey-5x5:100000")
if [[ $quick -eq 1 ]]; then
  seeds=1
  envs=("CartPole-v1:5000" "DoorKey-5x5:10000")
fi
mkdir -p "$out"
total=0
for algo in "${algo_list[@]}"; do total=$(( total + $(candidates "$algo" | wc -l) * ${#envs[@]} )); done
n=0
for algo in "${algo_list[@]}"; do
  while read -r name options; do
    for spec in "${envs[@]}"; do
      env="${spec%%:*}"
      steps="${spec##*:}"
      n=$(( n + 1 ))
      dir="$out/$env/$algo/$name"
      if [[ -f "$dir/summary.json" ]]; then
        echo "[$n/$total] $env $algo $name: kept"
        continue
      fi
      rm -rf "$dir"
      mkdir -p "$(dirname "$dir")"
      started=$(date +%s)
      # shellcheck disable=SC2086
      if ! "$bench" mdp --env "$env" --algo "$algo" --steps "$steps" --seeds "$seeds" \
          --seed-offset 1000 --eval-interval $(( steps / 10 )) --threads 2 --reward-noise \
          --progress off --out "$dir" $options >"$dir.log" 2>&1; then
        tail -n 5 "$dir.log" >&2
        echo "run_mdp_validation.sh: $env $algo $name failed" >&2
        exit 1
      fi
      echo "[$n/$total] $env $algo $name: $(tail -n 1 "$dir.log") ($(( $(date +%s) - started )) s)"
    done
  done < <(candidates "$algo")
done
/usr/bin/python3 "$root/tools/mdp_validation_report.py" "$out" --algos "$algos"
