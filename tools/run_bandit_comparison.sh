#!/usr/bin/env bash
# The Mushroom bandit comparison (paper §VII-A, Figs. 2-4), end to end:
#   1. all six algorithms, SEEDS seeds each (Fig. 2, summary and paired tables);
#   2. Fig. 3: BNL-IDS, BNL-TS, Boot-TS, BNN-TS at network update intervals 10, 25, 50, 100, 200;
#   3. Fig. 4: BNL-IDS at posterior update intervals 1, 5, 10, 25, 50 and lambda 0.01 ... 3;
#   4. plots and a Markdown summary (tools/plot_bandit.py).
# Reported seeds are 0 .. SEEDS-1 (the training hyperparameters were tuned on seeds 1000+).
#
# Usage: tools/run_bandit_comparison.sh [--quick] [--out DIR] [--seeds N] [--sweep-seeds N]
#                                       [--threads N] [--no-sweeps] [--figures DIR]
#                                       [--parts "main fig3 fig4"] [--steps N]
#   --quick        3 seeds for the comparison, 2 for the sweeps (a few minutes)
#   --out          results folder (default: out/bandit)
#   --figures      where the PNGs go (default: the results folder)
#   --parts        which of steps 1-3 to run (default all three; --no-sweeps = --parts main)
#   --steps        decisions per run (default: bnl-bench's, 4000)
# Environment: BNL_BUILD_DIR (default: build) holds bin/bnl-bench; it is configured and built
# if missing. Run from the repository root (the dataset path is relative to it).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="out/bandit"
seeds=20
sweep_seeds=5
threads=2
parts="main fig3 fig4"
steps=()
figures=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) seeds=3; sweep_seeds=2; shift ;;
    --out) out="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --sweep-seeds) sweep_seeds="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --no-sweeps) parts="main"; shift ;;
    --parts) parts="$2"; shift 2 ;;
    --steps) steps=(--steps "$2"); shift 2 ;;
    --figures) figures="$2"; shift 2 ;;
    *) echo "run_bandit_comparison.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

build="${BNL_BUILD_DIR:-build}"
bench="$build/bin/bnl-bench"
if [[ ! -x "$bench" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" --target bnl-bench -j "$threads"
fi

run() {  # run DIR SEEDS ARGS...
  local dir="$1" n="$2"
  shift 2
  "$bench" bandit --seeds "$n" --threads "$threads" --out "$out/$dir" "${steps[@]}" "$@"
}
wanted() { [[ " $parts " == *" $1 "* ]]; }

if wanted main; then
  for algo in bnl-ids bnl-ts boot-ts bnn-ts greedy uniform; do
    run "main/$algo" "$seeds" --algo "$algo"
  done
fi

if wanted fig3; then
  for k in 10 25 50 100 200; do
    for algo in bnl-ids bnl-ts boot-ts bnn-ts; do
      run "fig3/${algo}_k$k" "$sweep_seeds" --algo "$algo" --nn-update-interval "$k"
    done
  done
fi
if wanted fig4; then
  for m in 1 5 10 25 50; do
    run "fig4/blr_m$m" "$sweep_seeds" --algo bnl-ids --blr-update-interval "$m"
  done
  for l in 0.01 0.03 0.1 0.3 1 3; do
    run "fig4/lambda_$l" "$sweep_seeds" --algo bnl-ids --lambda "$l"
  done
fi

/usr/bin/python3 tools/plot_bandit.py "$out" ${figures:+--figures "$figures"}
