#!/usr/bin/env bash
# Trains the shipped formation policy (models/bnl_ids_formation.ckpt, models/README.md) from scratch:
# stage 1 plays episodes 0-3999 of configs/experiments/formation_learn_ship.yaml; stage 2 puts
# configs/experiments/formation_learn_ship_stage2.yaml in place of the run's config.yaml and
# resumes the same run (learner, replay buffer and optimiser as the checkpoint left them) in steps
# of 250 to episode 6000, keeping the policy checkpoint at 5000, 5250, 5500, 5750 and 6000
# episodes; `swarm average` then writes their weight average, DIR/policy_average.ckpt. The network
# trains without the safety shield. Last, the epistemic gate (issue 20): the average is evaluated
# without a gate on 200 fresh episodes (seed 4001) of configs/experiments/formation_learn_stage3.yaml
# (the Fig. 7 mix with the shield), and `swarm calibrate-gate --shield` writes
# DIR/policy_gated.ckpt with the gate at the 0.99 quantile of their zeta (fallback: the lookahead
# planner, core/formation/lookahead_planner.hpp) and the shield those runs played with: the
# shipped checkpoint (docs/results/formation.md, "Issue 20 (session 30)" and "(session 33)").
# Usage: tools/train_formation_policy.sh [--out DIR] [--transport inproc|dds]
#   --out DIR        run folder (default runs/formation_policy; overwritten)
#   --transport T    inproc (default, one process) or dds (world, 4 agents and the learner as
#                    processes); both give the same bytes in sync mode
# Prints the SHA-256 of DIR/policy_average.ckpt and DIR/policy_gated.ckpt. Exit 2 on bad arguments.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/runs/formation_policy
transport=inproc
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --transport) transport=${2:?--transport needs inproc or dds}; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "train_formation_policy: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case $transport in inproc|dds) ;; *) echo "train_formation_policy: --transport must be inproc or dds" >&2; exit 2 ;; esac
swarm=$root/build/bin/swarm
[ -x "$swarm" ] || bash "$root/tools/build.sh"

"$swarm" run "$root/configs/experiments/formation_learn_ship.yaml" --out "$out" --force \
    --episodes 4000 --transport "$transport"
cp "$root/configs/experiments/formation_learn_ship_stage2.yaml" "$out/config.yaml"
mkdir -p "$out/averaged"
parts=()
for episodes in 4250 4500 4750 5000 5250 5500 5750 6000; do
  "$swarm" run --resume "$out" --episodes "$episodes" --transport "$transport"
  cp "$out/checkpoints/policy.ckpt" "$out/averaged/policy_$episodes.ckpt"
  if [ "$episodes" -ge 5000 ]; then parts+=("$out/averaged/policy_$episodes.ckpt"); fi
done
"$swarm" average "$out" "${parts[@]}" --out "$out/policy_average.ckpt" --force
"$swarm" eval "$root/configs/experiments/formation_learn_stage3.yaml" \
    --checkpoint "$out/policy_average.ckpt" --out "$out/gate_calibration" --force --no-gate \
    --seed 4001 --episodes 200 --transport "$transport"
"$swarm" calibrate-gate "$out/policy_average.ckpt" "$out/gate_calibration" \
    --out "$out/policy_gated.ckpt" --quantile 0.99 --fallback lookahead --shield --force
sha256sum "$out/policy_average.ckpt" "$out/policy_gated.ckpt"
