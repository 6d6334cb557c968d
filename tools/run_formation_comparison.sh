#!/usr/bin/env bash
# Issue 20, item 5: the three-method comparison (BNL-IDS, BNL-TS, DQN) on the learned formation,
# with today's exploration defaults (issue 19), in process (`--transport inproc`: the same bytes as
# DDS in sync mode), every long job at `nice -n 19`, at most --jobs at once
# (docs/results/formation_comparison.md):
#   train   each method x training seed: `swarm run CONFIG` to the last of --episodes, stopping at
#           each earlier --keep point to copy its policy checkpoint (a --resume plays exactly the
#           uninterrupted run's episodes); wall and CPU seconds of each leg (/usr/bin/time -v)
#   eval    per trained policy: the epistemic gate calibrated on its training distribution (CONFIG,
#           --calibration-episodes of seed 4001, no gate; BNL policies only: DQN has no posterior),
#           then held-out `swarm eval` on the Fig. 7 scenes (seed 1001) and on every scene of
#           configs/scenarios/unseen/ (seed 3001), --eval-episodes each, with and without the
#           safety shield and with and without the gate; ORCA and scripted on the same episodes;
#           the kept checkpoints on the Fig. 7 scenes alone (no shield, no gate, --curve-episodes)
#   report  tools/plot_formation_comparison.py: curves and tables into OUT/report/
# Usage: tools/run_formation_comparison.sh [--out DIR] [--config YAML] [--stage all|train|eval|report]
#          [--algos "bnl-ids bnl-ts dqn"] [--seeds "1 2 3"] [--episodes N] [--keep "300 600 900"]
#          [--eval-episodes N] [--curve-episodes N] [--calibration-episodes N] [--jobs N] [--quick]
#   --out DIR       results (default runs/formation_comparison); a stage overwrites its own folders
#   --config YAML   training config (default configs/experiments/formation_learn.yaml)
#   --episodes N    training episodes per run (default 1200)
#   --keep LIST     earlier episode counts whose policy checkpoints are kept (default "300 600 900")
#   --eval-episodes N  episodes per scene and setting (default 100)
#   --curve-episodes N episodes per Fig. 7 scene for each kept checkpoint (default 50; 0: none)
#   --calibration-episodes N  gate calibration episodes (default 200)
#   --jobs N        long jobs at once (default 2)
#   --quick         1 seed, 60 episodes (keep 30), 5 evaluation episodes: the pipeline, in minutes
# Environment: BNL_BUILD_DIR (default build). Exit 2 on bad arguments, 1 when a job failed (its log
# is named).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$root/runs/formation_comparison
config=$root/configs/experiments/formation_learn.yaml
stage=all
algos="bnl-ids bnl-ts dqn"
seeds="1 2 3"
episodes=1200
keep="300 600 900"
eval_episodes=100
curve_episodes=50
calibration_episodes=200
jobs=2
die() { echo "run_formation_comparison: $*" >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case $1 in
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --config) config=${2:?--config needs a file}; shift 2 ;;
    --stage) stage=${2:?--stage needs all, train, eval or report}; shift 2 ;;
    --algos) algos=${2:?--algos needs a list}; shift 2 ;;
    --seeds) seeds=${2:?--seeds needs a list}; shift 2 ;;
    --episodes) episodes=${2:?--episodes needs a number}; shift 2 ;;
    --keep) keep=${2-}; shift 2 ;;
    --eval-episodes) eval_episodes=${2:?--eval-episodes needs a number}; shift 2 ;;
    --curve-episodes) curve_episodes=${2:?--curve-episodes needs a number}; shift 2 ;;
    --calibration-episodes) calibration_episodes=${2:?--calibration-episodes needs a number}; shift 2 ;;
    --jobs) jobs=${2:?--jobs needs a number}; shift 2 ;;
    --quick) seeds=1; episodes=60; keep=30; eval_episodes=5; curve_episodes=5
             calibration_episodes=10; shift ;;
    -h|--help) sed -n '2,30p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done
case $stage in all|train|eval|report) ;; *) die "--stage must be all, train, eval or report, not '$stage'" ;; esac
for n in "$episodes" "$eval_episodes" "$curve_episodes" "$calibration_episodes" "$jobs" $keep $seeds; do
  [[ $n =~ ^[0-9]+$ ]] || die "'$n' is not a whole number"
done
for k in $keep; do
  (( k > 0 && k < episodes )) || die "--keep $k is not between 0 and --episodes $episodes"
done
for a in $algos; do
  case $a in bnl-ids|bnl-ts|dqn) ;; *) die "--algos: '$a' is not bnl-ids, bnl-ts or dqn" ;; esac
done
[[ -f $config ]] || die "no training config $config"
(( jobs >= 1 )) || die "--jobs must be at least 1"
config=$(cd "$(dirname "$config")" && pwd)/$(basename "$config")
mkdir -p "$out"
out=$(cd "$out" && pwd)

build=${BNL_BUILD_DIR:-$root/build}
swarm=$build/bin/swarm
[[ -x $swarm ]] || die "$swarm is missing: build first (tools/build.sh)"
quiet=(--transport inproc --progress off --force)
# The held-out scenes and their seeds (1001: the reported Fig. 7 seed; 3001: the unseen suite's).
scenes=()
for s in formation_opposite formation_side formation_spread; do
  scenes+=("$root/configs/scenarios/$s.yaml:1001")
done
for f in "$root"/configs/scenarios/unseen/*.yaml; do scenes+=("$f:3001"); done

# ---- the job queue: at most $jobs background jobs; a failed job fails the script at the end ----
failed=$out/failed_jobs.txt
declare -A job_log=()
reap() {  # waits for one job; a failed one's log goes into $failed
  local pid
  if wait -n -p pid; then :; else echo "${job_log[$pid]}" >> "$failed"; fi
  unset "job_log[$pid]"
}
submit() {  # submit LOG COMMAND...: runs COMMAND in the background (set -e holds), output to LOG
  local log=$1; shift
  while (( ${#job_log[@]} >= jobs )); do reap; done
  mkdir -p "$(dirname "$log")"
  ( "$@" ) > "$log" 2>&1 &
  job_log[$!]=$log
}
drain() {
  while (( ${#job_log[@]} > 0 )); do reap; done
  if [[ -s $failed ]]; then
    echo "run_formation_comparison: failed jobs (see their logs):" >&2
    cat "$failed" >&2
    exit 1
  fi
}
timed() {  # timed TIME_FILE COMMAND...: COMMAND at nice 19, wall and CPU seconds into TIME_FILE
  local file=$1; shift
  /usr/bin/time -v -o "$file" nice -n 19 "$@"
}
rm -f "$failed"

# ---- train ----
train_one() {  # train_one ALGO SEED
  local algo=$1 seed=$2 dir=$out/train/$1_seed$2
  rm -rf "$dir"
  mkdir -p "$dir.kept"
  local first=1
  for n in $keep $episodes; do
    echo "$(date -u +%T) $algo seed $seed: to episode $n (load $(cut -d' ' -f1-3 /proc/loadavg))"
    if (( first )); then
      timed "$dir.kept/time_$n.txt" "$swarm" run "$config" --policy "$algo" --seed "$seed" \
          --episodes "$n" --out "$dir" "${quiet[@]}"
      first=0
    else
      timed "$dir.kept/time_$n.txt" "$swarm" run --resume "$dir" --episodes "$n" \
          --transport inproc --progress off
    fi
    cp "$dir/checkpoints/policy.ckpt" "$dir.kept/policy_$n.ckpt"
  done
  mv "$dir.kept" "$dir/kept"
  echo "$(date -u +%T) $algo seed $seed: done"
}
if [[ $stage == all || $stage == train ]]; then
  for seed in $seeds; do
    for algo in $algos; do
      rm -rf "$out/train/${algo}_seed$seed.kept"
      echo "== training $algo, seed $seed, $episodes episodes (log $out/logs/train_${algo}_seed$seed.log)"
      submit "$out/logs/train_${algo}_seed$seed.log" train_one "$algo" "$seed"
    done
  done
  drain
fi
