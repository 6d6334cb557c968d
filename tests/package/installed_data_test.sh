#!/usr/bin/env bash
# An installed tree resolves its own data (issue 22): installs the `runtime` component of BUILD
# into a temporary prefix and, from a folder that holds none of the project's files, names the
# shipped configs, the shipped policy and bnl-bench's dataset by their paths in the source tree.
# They are found under PREFIX/share/bnl-swarm/, and --help says so. Nothing outside the temporary
# folder changes.
# Usage: installed_data_test.sh BUILD_DIR
set -euo pipefail
build=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "installed_data_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" --component runtime >"$tmp/install.log"
share="$tmp/prefix/share/bnl-swarm"
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
swarm="$tmp/prefix/bin/swarm"

out=$("$swarm" validate configs/scenarios/formation_side.yaml) ||
  fail "validate of an installed config failed: $out"
[[ "$out" == "$share/configs/scenarios/formation_side.yaml: ok" ]] ||
  fail "validate did not read the installed config: $out"

"$swarm" eval configs/scenarios/formation_opposite.yaml --checkpoint models/bnl_ids_formation.ckpt \
  --out run --episodes 1 --transport inproc --progress off >"$tmp/eval.log" 2>&1 ||
  { cat "$tmp/eval.log"; fail "eval with the installed config and policy failed"; }
[[ -f run/metrics.json ]] || fail "eval wrote no run/metrics.json"

# A file of that name in the current folder wins over the installed one.
mkdir -p configs/scenarios
sed 's/max_steps: [0-9]*/max_steps: 0/' "$share/configs/scenarios/formation_side.yaml" \
  >configs/scenarios/formation_side.yaml
if "$swarm" validate configs/scenarios/formation_side.yaml >"$tmp/local.log" 2>&1; then
  fail "validate took the installed config instead of the local one: $(cat "$tmp/local.log")"
fi
grep -q "^configs/scenarios/formation_side.yaml" "$tmp/local.log" ||
  fail "the local config's error does not name it: $(cat "$tmp/local.log")"

"$swarm" run --help | grep -q "share/bnl-swarm" || fail "swarm run --help does not name share/bnl-swarm"
"$swarm" eval --help | grep -q "share/bnl-swarm" || fail "swarm eval --help does not name share/bnl-swarm"
if [[ -x "$tmp/prefix/bin/bnl-bench" ]]; then
  "$tmp/prefix/bin/bnl-bench" bandit --algo uniform --steps 20 --seeds 1 --out bandit \
    >"$tmp/bandit.log" 2>&1 || { cat "$tmp/bandit.log"; fail "bnl-bench bandit missed its dataset"; }
  "$tmp/prefix/bin/bnl-bench" bandit --help | grep -q "share/bnl-swarm" ||
    fail "bnl-bench bandit --help does not name share/bnl-swarm"
fi
echo "installed_data_test: ok"
