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
#          [--algos "bnl-ids bnl-ts dqn"] [--seeds "1 2 3"] [--episodes N] [--keep "300"]
#          [--eval-episodes N] [--curve-episodes N] [--calibration-episodes N] [--jobs N] [--quick]
#   --out DIR       results (default runs/formation_comparison); a stage overwrites its own folders
#   --config YAML   training config (default configs/experiments/formation_learn.yaml)
#   --episodes N    training episodes per run (default 600)
#   --keep LIST     earlier episode counts whose policy checkpoints are kept (default 300)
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
episodes=600
keep=300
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
[[ -x /usr/bin/time ]] || die "/usr/bin/time is missing (Debian package time)"
# The runs use a copy of swarm outside the source tree: it finds no tools/plot_*.py, so no run folder
# draws plots (logs/plot.log says so; each draw starts matplotlib, about a minute at nice 19 on a
# busy machine, for hundreds of run folders). The report step draws what the comparison needs.
runner=$out/noplot/bin/swarm
mkdir -p "$(dirname "$runner")"
cp "$swarm" "$runner.new" && mv -f "$runner.new" "$runner"   # a new inode: a running copy is left alone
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
# One job per leg (a run to one kept point), all runs' first legs before any second leg, so a cut
# budget leaves every run at the same episode. A leg already done is skipped, and a longer
# --episodes continues the runs, so the stage can be re-run.
leg_done() {  # leg_done DIR N: the run in DIR finished episode N (metrics.json of that leg)
  /usr/bin/python3 -c 'import json, sys
m = json.load(open(sys.argv[1]))
sys.exit(0 if m["episodes"] == int(sys.argv[2]) and not m["interrupted"] else 1)' \
      "$1/metrics.json" "$2" 2> /dev/null
}
train_leg() {  # train_leg ALGO SEED N PREV: the run ALGO_seedSEED from episode PREV to N
  local algo=$1 seed=$2 n=$3 prev=$4 dir=$out/train/$1_seed$2
  local previous_log=$out/logs/train_$1_seed$2_$4.log
  if [[ -f $dir/kept/policy_$n.ckpt ]]; then echo "$algo seed $seed: episode $n done before"; return 0; fi
  while (( prev > 0 )) && [[ ! -f $dir/kept/policy_$prev.ckpt ]]; do
    if grep -qxF "$previous_log" "$failed" 2> /dev/null; then
      echo "$algo seed $seed: the leg to episode $prev failed ($previous_log)" >&2; return 1
    fi
    sleep 10
  done
  echo "$(date -u +%T) $algo seed $seed: to episode $n (load $(cut -d' ' -f1-3 /proc/loadavg))"
  local time_file=$dir/kept/time_${n}_$(date +%s).txt
  if (( prev == 0 )); then
    rm -rf "$dir"
    mkdir -p "$dir/kept"
    timed "$time_file" "$runner" run "$config" --policy "$algo" --seed "$seed" --episodes "$n" \
        --out "$dir" "${quiet[@]}"
  elif ! leg_done "$dir" "$n"; then
    timed "$time_file" "$runner" run --resume "$dir" --episodes "$n" --transport inproc \
        --progress off
  fi
  cp "$dir/checkpoints/policy.ckpt" "$dir/kept/policy_$n.ckpt"
  echo "$(date -u +%T) $algo seed $seed: episode $n reached"
}
if [[ $stage == all || $stage == train ]]; then
  prev=0
  for n in $keep $episodes; do
    for seed in $seeds; do
      for algo in $algos; do
        echo "== training $algo, seed $seed, to episode $n (log $out/logs/train_${algo}_seed${seed}_$n.log)"
        submit "$out/logs/train_${algo}_seed${seed}_$n.log" train_leg "$algo" "$seed" "$n" "$prev"
      done
    done
    prev=$n
  done
  drain
fi

# ---- eval ----
shield_block=$'learning:\n  safety_shield: {enabled: true, horizon_s: 1.0, margin_m: 0.0}   # as the shipped policy\n'
scene_config() {  # scene_config ENTRY SHIELD(0|1): the config file of a held-out scene
  local config=${1%:*}
  if (( $2 )); then echo "$out/scenes/shield/$(basename "$config")"; else echo "$config"; fi
}
write_shield_scenes() {  # each held-out scene with the shipped shield's learning block
  mkdir -p "$out/scenes/shield"
  local entry config
  for entry in "${scenes[@]}"; do
    config=${entry%:*}
    if grep -q '^learning:' "$config"; then
      die "$config has a learning section already; cannot add the shield to it"
    fi
    { cat "$config"; printf '%s' "$shield_block"; } > "$out/scenes/shield/$(basename "$config")"
  done
}
eval_settings() {  # the settings of ALGO: alone, shield, and for BNL policies gate, shield_gate
  if [[ $1 == dqn ]]; then echo "alone shield"; else echo "alone shield gate shield_gate"; fi
}
eval_one() {  # eval_one ALGO SEED: calibration, the held-out scenes, the kept checkpoints
  local algo=$1 seed=$2 train=$out/train/$1_seed$2 dir=$out/eval/$1_seed$2
  local final=$train/kept/policy_$episodes.ckpt
  [[ -f $final ]] || { echo "no trained policy $final (run --stage train first)" >&2; return 1; }
  rm -rf "$dir"
  mkdir -p "$dir"
  local start=$SECONDS ckpt=$final
  if [[ $algo != dqn ]]; then
    echo "$(date -u +%T) $algo seed $seed: gate calibration"
    nice -n 19 "$runner" eval "$config" --checkpoint "$final" --no-gate --seed 4001 \
        --episodes "$calibration_episodes" --out "$dir/calibration" "${quiet[@]}"
    nice -n 19 "$runner" calibrate-gate "$final" "$dir/calibration" --out "$dir/gated.ckpt" \
        --quantile 0.99 --fallback orca --force
    ckpt=$dir/gated.ckpt
  fi
  local entry setting name gate shield
  for entry in "${scenes[@]}"; do
    name=$(basename "${entry%:*}" .yaml)
    for setting in $(eval_settings "$algo"); do
      shield=0; gate=(--no-gate)
      [[ $setting == shield* ]] && shield=1
      [[ $setting == *gate ]] && gate=()
      echo "$(date -u +%T) $algo seed $seed: $name, $setting (load $(cut -d' ' -f1 /proc/loadavg))"
      nice -n 19 "$runner" eval "$(scene_config "$entry" "$shield")" --checkpoint "$ckpt" \
          "${gate[@]}" --seed "${entry##*:}" --episodes "$eval_episodes" \
          --out "$dir/$name/$setting" "${quiet[@]}" > /dev/null
    done
  done
  if (( curve_episodes > 0 )); then
    local k
    for k in $keep; do
      for entry in "${scenes[@]:0:3}"; do
        name=$(basename "${entry%:*}" .yaml)
        echo "$(date -u +%T) $algo seed $seed: checkpoint $k on $name"
        nice -n 19 "$runner" eval "${entry%:*}" --checkpoint "$train/kept/policy_$k.ckpt" \
            --no-gate --seed "${entry##*:}" --episodes "$curve_episodes" \
            --out "$dir/curve/$k/$name" "${quiet[@]}" > /dev/null
      done
    done
  fi
  echo "$((SECONDS - start))" > "$dir/wall_seconds.txt"
  echo "$(date -u +%T) $algo seed $seed: evaluated in $((SECONDS - start)) s"
}
eval_baselines() {  # ORCA and scripted on every held-out scene
  local entry name policy
  for entry in "${scenes[@]}"; do
    name=$(basename "${entry%:*}" .yaml)
    for policy in orca scripted; do
      echo "$(date -u +%T) $policy: $name"
      nice -n 19 "$runner" run "${entry%:*}" --policy "$policy" --seed "${entry##*:}" \
          --episodes "$eval_episodes" --out "$out/eval/baselines/$name/$policy" "${quiet[@]}" \
          > /dev/null
    done
  done
  touch "$out/eval/baselines/done"
}
if [[ $stage == all || $stage == eval ]]; then
  write_shield_scenes
  for seed in $seeds; do
    for algo in $algos; do
      echo "== evaluating $algo, seed $seed (log $out/logs/eval_${algo}_seed$seed.log)"
      submit "$out/logs/eval_${algo}_seed$seed.log" eval_one "$algo" "$seed"
    done
  done
  if [[ ! -f $out/eval/baselines/done ]]; then
    echo "== ORCA and scripted (log $out/logs/eval_baselines.log)"
    submit "$out/logs/eval_baselines.log" eval_baselines
  fi
  drain
fi

# ---- report ----
if [[ $stage == all || $stage == report ]]; then
  /usr/bin/python3 "$root/tools/plot_formation_comparison.py" "$out" --episodes "$episodes"
fi
