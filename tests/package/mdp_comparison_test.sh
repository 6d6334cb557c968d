#!/usr/bin/env bash
# tools/run_mdp_comparison.sh and tools/mdp_comparison_report.py (the Fig. 5 script): bad
# arguments exit 2 with one line; a tiny two-method comparison writes a table with one row per
# method and the paired line, and fig5.png; a second call keeps the finished runs; a malformed run
# folder makes the report exit 2.
# Usage: mdp_comparison_test.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
script="$1/tools/run_mdp_comparison.sh"
report="$1/tools/mdp_comparison_report.py"
export BNL_BUILD_DIR="$2"
source "$(dirname "$0")/script_checks.sh"
expect 0 "Usage: tools/run_mdp_comparison.sh --out DIR" --help
expect 2 "--out is required" --algos bnl-ids
expect 2 "--seeds needs a positive integer, got '0'" --out "$tmp/x" --seeds 0
expect 2 "--envs takes task:steps pairs, got 'CartPole-v1'" --out "$tmp/x" --envs CartPole-v1
expect 2 "unknown argument '--fast'" --out "$tmp/x" --fast

run="$tmp/run"
expect 0 "table: $run/summary.md" --out "$run" --algos bnl-ids,dqn --envs CartPole-v1:1500 \
  --seeds 2 --threads 2
grep -q "^| BNL-IDS | .* | [0-2] / 2 | " "$run/summary.md" || fail "no BNL-IDS row in summary.md"
grep -q "^| DQN | " "$run/summary.md" || fail "no DQN row in summary.md"
grep -q "BNL-IDS against DQN, per seed: final return [0-2] higher" "$run/summary.md" ||
  fail "no paired comparison in summary.md"
[[ -s "$run/fig5.png" ]] || fail "no fig5.png"
expect 0 "CartPole-v1 bnl-ids: kept" --out "$run" --algos bnl-ids,dqn --envs CartPole-v1:1500 \
  --seeds 2

echo "{" >"$run/CartPole-v1/dqn/summary.json"
got=0
/usr/bin/python3 "$report" "$run" --algos bnl-ids,dqn --envs CartPole-v1 >"$tmp/out" 2>&1 || got=$?
[[ $got -eq 2 ]] && grep -q "is malformed" "$tmp/out" || fail "malformed summary.json -> exit $got"

finish mdp_comparison_test
