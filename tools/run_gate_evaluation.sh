#!/usr/bin/env bash
# Issue 20's measurement of the epistemic gate and the teammate-aware shield: calibrates the gate
# of a checkpoint on its training distribution (200 episodes of configs/experiments/
# formation_learn_stage3.yaml, seed 4001, no gate), then evaluates, in process, on the three
# Fig. 7 scenes (seed 1001) and on every scene of configs/scenarios/unseen/ (seed 3001): the
# checkpoint gated (with --fallback), ungated (--no-gate), ORCA and scripted, N episodes each.
# Prints one markdown table: success, collisions, and the share of learned decisions on which
# the gate closed (decisions.csv column gate).
# Usage: tools/run_gate_evaluation.sh [--checkpoint CKPT] [--episodes N] [--out DIR]
#                                     [--quantile Q] [--fallback F] [--gated-only]
#   --checkpoint CKPT  policy checkpoint (default models/bnl_ids_formation.ckpt)
#   --episodes N       episodes per scene and policy (default 100)
#   --out DIR          folder of the runs (default runs/gate_evaluation; overwritten)
#   --quantile Q       zeta quantile of the gate's threshold (default 0.99, swarm calibrate-gate's)
#   --fallback F       whom the gate hands over to: lookahead (default), orca or conservative
#   --gated-only       run only the gated checkpoint (the other columns print "-"): the ungated,
#                      ORCA and scripted runs do not depend on the threshold
# Exit 2 on bad arguments.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
ckpt=$root/models/bnl_ids_formation.ckpt
episodes=100
out=$root/runs/gate_evaluation
quantile=0.99
fallback=lookahead
gated_only=0
while [ $# -gt 0 ]; do
  case $1 in
    --checkpoint) ckpt=${2:?--checkpoint needs a file}; shift 2 ;;
    --episodes) episodes=${2:?--episodes needs a number}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --quantile) quantile=${2:?--quantile needs a number in (0, 1]}; shift 2 ;;
    --fallback) fallback=${2:?--fallback needs lookahead, orca or conservative}; shift 2 ;;
    --gated-only) gated_only=1; shift ;;
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run_gate_evaluation: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
swarm=$root/build/bin/swarm
[ -x "$swarm" ] || bash "$root/tools/build.sh"
mkdir -p "$out"
quiet=(--transport inproc --progress off --force)

"$swarm" eval "$root/configs/experiments/formation_learn_stage3.yaml" --checkpoint "$ckpt" \
    --out "$out/calibration" --no-gate --seed 4001 --episodes 200 "${quiet[@]}" > /dev/null
"$swarm" calibrate-gate "$ckpt" "$out/calibration" --out "$out/gated.ckpt" \
    --quantile "$quantile" --fallback "$fallback" --force

scenes=()
for s in formation_opposite formation_side formation_spread; do
  scenes+=("$root/configs/scenarios/$s.yaml:1001")
done
for f in "$root"/configs/scenarios/unseen/*.yaml; do scenes+=("$f:3001"); done

for entry in "${scenes[@]}"; do
  config=${entry%:*}
  seed=${entry##*:}
  name=$(basename "$config" .yaml)
  "$swarm" eval "$config" --checkpoint "$out/gated.ckpt" --out "$out/$name/gated" \
      --seed "$seed" --episodes "$episodes" "${quiet[@]}" > /dev/null
  [ "$gated_only" = 1 ] && continue
  "$swarm" eval "$config" --checkpoint "$out/gated.ckpt" --out "$out/$name/ungated" --no-gate \
      --seed "$seed" --episodes "$episodes" "${quiet[@]}" > /dev/null
  for policy in orca scripted; do
    "$swarm" run "$config" --policy "$policy" --out "$out/$name/$policy" \
        --seed "$seed" --episodes "$episodes" "${quiet[@]}" > /dev/null
  done
done

python3 - "$out" "${scenes[@]}" <<'PY'
import csv, json, os, sys
out, scenes = sys.argv[1], sys.argv[2:]
def cell(run):
    if not os.path.exists(os.path.join(run, "metrics.json")):
        return "-"
    m = json.load(open(os.path.join(run, "metrics.json")))
    return f"{100 * m['success_rate']:.0f} / {100 * m['collision_rate']:.0f}"
def gate_share(run):
    rows = [r for r in csv.DictReader(open(os.path.join(run, "decisions.csv"))) if r["gate"]]
    return 100.0 * sum(r["gate"] == "1" for r in rows) / max(1, len(rows))
print("| scene | gated | ungated | ORCA | scripted | gate closed (% of decisions) |")
print("|---|---|---|---|---|---|")
for entry in scenes:
    name = os.path.basename(entry.rsplit(":", 1)[0])[:-5]
    runs = [os.path.join(out, name, p) for p in ("gated", "ungated", "orca", "scripted")]
    print(f"| {name} | " + " | ".join(cell(r) for r in runs) +
          f" | {gate_share(runs[0]):.2f} |")
PY
