#!/usr/bin/env bash
# One command per figure of the paper: builds what the figure needs (tools/build.sh), runs its
# experiment and leaves the plot and a results table in runs/<figure>/ (or --out).
#
# Usage: tools/reproduce.sh FIGURE [--quick] [--out DIR] [--no-build]
#   fig2   Mushroom bandit (§VII-A): cumulative regret of BNL-IDS, BNL-TS, Boot-TS, BNN-TS,
#          greedy and uniform. Full: 20 seeds x 4000 steps (a few minutes on 2 cores).
#          --quick: 3 seeds x 2000 steps.
#   fig3   Mushroom: final regret and wall time against the network update interval K
#          (10 ... 200) for the four Bayesian methods. Full: 5 seeds x 4000 steps (about 10 min).
#          --quick: 2 seeds x 1000 steps.
#   fig4   Mushroom: BNL-IDS against the posterior update interval M and the IDS lambda.
#          Full: 5 seeds x 4000 steps (a few minutes). --quick: 2 seeds x 1000 steps.
#   fig5   the MDP tasks with reward noise (§VII-B): BNL-IDS, BDQN, BootDQN, BootIDS and DQN on
#          CartPole, Acrobot, MountainCar, LunarLander and DoorKey-5x5 (tools/run_mdp_comparison.sh),
#          each method with the settings of the validation protocol (tools/run_mdp_validation.sh,
#          docs/results/mdp.md). Full: 5 seeds, 50k-300k steps per task (about 40 min on 2 cores).
#          --quick: 2 seeds and a tenth of each budget (a few minutes).
#   fig6   Pendulum, sparse Pendulums and HalfCheetah, DDPG vs BDDPG (§VII-C): 5 seeds x 50000
#          steps on Pendulum, 1000000 on the sparse ones, 100000 on HalfCheetah (about 1 h on
#          2 cores). --quick: 2 seeds x 5000 steps.
#   fig7   learned formation with dynamic obstacles (§VII-D) over DDS: trains BNL-IDS, BNL-TS and
#          DQN (3 seeds x 2000 episodes, several hours), evaluates them, the shipped policy
#          (models/bnl_ids_formation.ckpt) and the consensus, scripted and ORCA baselines on 200
#          held-out episodes per pattern, and draws the Fig. 7 trajectories.
#          --quick: the shipped policy and the baselines on 10 episodes per pattern, plus a
#          100-episode BNL-IDS training run evaluated the same way (a few minutes).
#   --out  results folder (default: runs/<figure> in the repository)
#   --no-build  use the programs already built in the build folder as they are (no configure, no
#          build, no Debian packages); refused when a program the figure needs is missing there
# Environment: BNL_BUILD_DIR (default: build in the repository). Without --no-build, an existing
# build folder (BNL_BUILD_DIR or build/, with its CMakeCache.txt) is brought up to date with
# `cmake --build` of the figure's targets only, keeping its own configuration; a missing one is
# configured and built by tools/build.sh (which installs the Debian packages first).
# Exit status: 0 done, 1 the build or the experiment failed, 2 bad arguments.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
figures="fig2 fig3 fig4 fig5 fig6 fig7"

usage() { sed -n '2,/^set -euo/p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; }
bad() {
  echo "reproduce.sh: $1 (figures: ${figures// /, }; see --help)" >&2
  exit 2
}

figure=""
quick=0
out=""
no_build=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --quick) quick=1; shift ;;
    --no-build) no_build=1; shift ;;
    --out)
      [[ $# -ge 2 && -n "$2" ]] || bad "--out needs a folder"
      out="$2"; shift 2 ;;
    -*) bad "unknown option '$1'" ;;
    *)
      [[ -z "$figure" ]] || bad "one figure at a time, got '$figure' and '$1'"
      figure="$1"; shift ;;
  esac
done
[[ -n "$figure" ]] || bad "which figure?"
[[ " $figures " == *" $figure "* ]] || bad "unknown figure '$figure'"

build="$(realpath -m "${BNL_BUILD_DIR:-$root/build}")"
case "$figure" in
  fig2|fig3|fig4|fig5|fig6) targets="bnl-bench" ;;
  fig7) targets="swarm swarm-world swarm-agent swarm-learner" ;;
esac
if [[ $no_build -eq 1 ]]; then
  for t in $targets; do
    if [[ ! -x "$build/bin/$t" ]]; then
      echo "reproduce.sh: --no-build: no $build/bin/$t (build it, or set BNL_BUILD_DIR to the" \
        "build folder that has it)" >&2
      exit 2
    fi
  done
fi

out="$(realpath -m "${out:-$root/runs/$figure}")"
# The folder is emptied first (so that no earlier run's results mix into the table), but only
# when it is new, empty or made by this script.
marker="$out/.reproduce"
if [[ -d "$out" && -n "$(ls -A "$out")" && ! -f "$marker" ]]; then
  bad "'$out' holds files this script did not write; pass another --out"
fi
rm -rf "$out"
mkdir -p "$out"
echo "$figure" >"$marker"

if [[ $no_build -eq 1 ]]; then
  echo "== using the programs in $build/bin as they are (--no-build)"
elif [[ -f "$build/CMakeCache.txt" ]]; then
  echo "== updating $targets in the existing build $build (log: $out/build.log)"
  # shellcheck disable=SC2086
  cmake --build "$build" --target $targets >"$out/build.log" 2>&1 ||
    { tail -n 30 "$out/build.log" >&2; echo "reproduce.sh: the build failed" >&2; exit 1; }
else
  echo "== building $targets (tools/build.sh into $build; log: $out/build.log)"
  BNL_BUILD_DIR="$build" BNL_TARGETS="$targets" bash "$root/tools/build.sh" >"$out/build.log" 2>&1 ||
    { tail -n 30 "$out/build.log" >&2; echo "reproduce.sh: the build failed" >&2; exit 1; }
fi

started=$(date +%s)
case "$figure" in
  fig2|fig3|fig4)
    part=main
    [[ "$figure" == fig2 ]] || part="$figure"
    args=(--parts "$part" --out "$out")
    if [[ $quick -eq 1 ]]; then
      if [[ "$figure" == fig2 ]]; then
        args+=(--seeds 3 --steps 2000)
      else
        args+=(--sweep-seeds 2 --steps 1000)
      fi
    fi
    (cd "$root" && BNL_BUILD_DIR="$build" bash tools/run_bandit_comparison.sh "${args[@]}")
    case "$figure" in
      fig2) plots=("$out/bandit_regret.png") ;;
      fig3) plots=("$out/bandit_fig3.png") ;;
      fig4) plots=("$out/bandit_fig4.png") ;;
    esac
    table="$out/summary.md"
    ;;
  fig5)
    args=(--out "$out")
    [[ $quick -eq 1 ]] && args+=(--quick)
    BNL_BUILD_DIR="$build" bash "$root/tools/run_mdp_comparison.sh" "${args[@]}"
    plots=("$out/fig5.png")
    table="$out/summary.md"
    ;;
  fig6)
    args=(--out "$out")
    if [[ $quick -eq 1 ]]; then args+=(--quick); fi
    BNL_BUILD_DIR="$build" bash "$root/tools/run_control_comparison.sh" "${args[@]}"
    plots=("$out/fig6.png")
    table="$out/summary.md"
    ;;
  fig7)
    args=(--out "$out")
    if [[ $quick -eq 1 ]]; then args+=(--algos bnl-ids --seeds 1 --episodes 100 --eval-episodes 10); fi
    BNL_BUILD_DIR="$build" bash "$root/tools/run_formation_experiment.sh" "${args[@]}"
    plots=("$out"/fig7_{opposite,side,spread}.png "$out/training_curves.png")
    table="$out/evaluation.md"
    ;;
esac

for f in "${plots[@]}" "$table"; do
  [[ -s "$f" ]] || { echo "reproduce.sh: the experiment left no $f" >&2; exit 1; }
done
note=""
[[ $quick -eq 1 ]] && note=" (--quick: a small version; its numbers are not the paper's)"
echo "== $figure done in $(( $(date +%s) - started )) s$note"
echo "plots: ${plots[*]}"
echo "table: $table"
