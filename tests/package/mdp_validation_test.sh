#!/usr/bin/env bash
# tools/run_mdp_validation.sh and tools/mdp_validation_report.py (the protocol that chose the MDP
# exploration defaults, docs/results/mdp.md): bad arguments exit 2 with one line; the report
# scores hand-made candidate folders by the protocol's rule (the mean over the two tasks of the
# normalised final return, ties broken by the mean over the evaluations), names the best in
# chosen.json and validation.md, and refuses a method without a complete candidate.
# Usage: mdp_validation_test.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
script="$1/tools/run_mdp_validation.sh"
report="$1/tools/mdp_validation_report.py"
export BNL_BUILD_DIR="$2"
source "$(dirname "$0")/script_checks.sh"

expect 0 "Usage: tools/run_mdp_validation.sh --out DIR" --help
expect 2 "--out is required" --algos bnl-ids
expect 2 "unknown algorithm 'nope'" --out "$tmp/x" --algos nope
expect 2 "unknown argument '--seeds'" --out "$tmp/x" --seeds 3

# candidate ENV ALGO NAME FINAL0 FINAL1 CURVE_MEAN: a finished run folder of two seeds.
candidate() {
  local dir="$tmp/val/$1/$2/$3"
  mkdir -p "$dir"
  local mean
  mean=$(/usr/bin/python3 -c "print(($4 + $5) / 2)")
  cat >"$dir/summary.json" <<JSON
{"final_mean": $mean, "per_seed": [{"final_return": $4}, {"final_return": $5}]}
JSON
  printf 'step,mean,std,train_seconds_mean,seed_1000,seed_1001\n1,%s,0,1,0,0\n2,%s,0,2,0,0\n' \
    "$6" "$6" >"$dir/curves.csv"
}
# a: CartPole 500/500 (1.0), DoorKey 0/0 (0.0): score 0.5.
# b: CartPole 250/250 (0.5), DoorKey 0.9/0.7 (0.8): score 0.65, the best.
# c: ties b on the final score but learns later (a smaller mean over the evaluations).
candidate CartPole-v1 bnl-ids a 500 500 400
candidate DoorKey-5x5 bnl-ids a 0 0 0
candidate CartPole-v1 bnl-ids b 250 250 200
candidate DoorKey-5x5 bnl-ids b 0.9 0.7 0.5
candidate CartPole-v1 bnl-ids c 250 250 100
candidate DoorKey-5x5 bnl-ids c 0.7 0.9 0.5
candidate CartPole-v1 bnl-ids d 500 500 400  # no DoorKey run: incomplete, not ranked
got=0
/usr/bin/python3 "$report" "$tmp/val" --algos bnl-ids >"$tmp/out" 2>&1 || got=$?
[[ $got -eq 0 ]] || fail "report exit $got: $(cat "$tmp/out")"
grep -q '"bnl-ids": "b"' "$tmp/val/chosen.json" || fail "chosen.json: $(cat "$tmp/val/chosen.json")"
grep -q "## bnl-ids: chosen \`b\`" "$tmp/val/validation.md" || fail "validation.md names no choice"
order=$(grep -o '^| `[a-d]`' "$tmp/val/validation.md" | tr -d '|` ' | paste -sd,)
[[ "$order" == "b,c,a" ]] || fail "ranking $order, want b,c,a"
got=0
/usr/bin/python3 "$report" "$tmp/val" --algos bnl-ts >"$tmp/out" 2>&1 || got=$?
[[ $got -eq 1 ]] && grep -q "no complete candidate for bnl-ts" "$tmp/out" ||
  fail "a method without candidates: exit $got, $(cat "$tmp/out")"

finish mdp_validation_test
