#!/usr/bin/env bash
# `cmake --install` puts the Python package where Debian's python3 looks (lib/python3/
# dist-packages under the prefix; /usr/lib/python3/dist-packages for the .deb), and the installed
# package works from any folder: it imports, steps an env, finds the installed swarm program and
# the installed scenarios. Installs the runtime component into a temporary prefix only.
# Usage: install_test.sh BUILD_DIR PYTHON3
set -euo pipefail
build=$1
python=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "python install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" --component runtime >"$tmp/install.log"
site=$tmp/prefix/lib/python3/dist-packages
compgen -G "$site/bnl_swarm/_core*.so" >/dev/null || fail "no extension module in $site/bnl_swarm"
[[ -f $site/bnl_swarm/__init__.py ]] || fail "no __init__.py in $site/bnl_swarm"

cd "$tmp"  # any folder: not the source or build tree
env -u BNL_SWARM_BIN -u BNL_SOURCE_DIR PYTHONPATH="$site" "$python" - "$tmp/prefix" <<'PY' ||
import sys
from pathlib import Path
import bnl_swarm
prefix = Path(sys.argv[1]).resolve()
assert Path(bnl_swarm.__file__).resolve().is_relative_to(prefix), bnl_swarm.__file__
env = bnl_swarm.make("CartPole-v1")
env.reset(seed=0)
assert len(env.step(1)) == 5
assert bnl_swarm.swarm_program().resolve() == prefix / "bin" / "swarm", bnl_swarm.swarm_program()
config = bnl_swarm.data_path("configs/scenarios/formation_no_obstacles.yaml")
assert config.resolve().is_relative_to(prefix / "share" / "bnl-swarm"), config
formation = bnl_swarm.FormationEnv(config)
formation.reset(seed=1)
formation.step(None)
print("installed bnl_swarm works:", bnl_swarm.__file__)
PY
  fail "the installed package does not work from $tmp"
