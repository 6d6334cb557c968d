#!/usr/bin/env bash
# Builds the .deb of BUILD with CPack into a temporary folder and checks it without touching the
# host's installed packages: its file list (dpkg-deb -c), its Depends and Recommends (dpkg-deb -f;
# libccd comes in through libfcl's own Depends), and that the extracted programs run a scenario
# the package ships (dpkg-deb -x into a temporary root, then `swarm run` in process, 2 episodes).
# Usage: deb_test.sh BUILD_DIR
set -euo pipefail
build=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "deb_test: $*" >&2; exit 1; }

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/pkg" >"$tmp/cpack.log" 2>&1 ||
  { cat "$tmp/cpack.log"; fail "cpack -G DEB failed"; }
debs=("$tmp"/pkg/*.deb)
[[ ${#debs[@]} -eq 1 && -f "${debs[0]}" ]] || fail "expected one .deb, got: ${debs[*]}"
deb=${debs[0]}
echo "deb_test: built $(basename "$deb") ($(du -h "$deb" | cut -f1))"

dpkg-deb -c "$deb" | awk '{print $NF}' >"$tmp/files.txt"
share=./usr/share/bnl-swarm
for f in ./usr/bin/swarm ./usr/bin/swarm-world ./usr/bin/swarm-agent ./usr/bin/swarm-learner \
         ./usr/bin/bnl-bench \
         $share/configs/scenarios/formation_opposite.yaml $share/configs/experiments/formation_learn.yaml \
         $share/models/bnl_ids_formation.ckpt $share/tools/plot_trajectories.py \
         $share/data/mushroom/agaricus-lepiota.data $share/idl/swarm.idl \
         ./usr/share/doc/bnl-swarm/docs/run_folder.md ./usr/share/doc/bnl-swarm/docs/architecture.md \
         ./usr/include/bnl_swarm/core/math/bayes_linreg.hpp ./usr/lib/libbnl_core_learning.a \
         ./usr/lib/cmake/bnl_swarm/bnl_swarmConfig.cmake; do
  grep -qxF "$f" "$tmp/files.txt" || fail "the package lacks $f"
done

# The installed IDL is what a participant of one's own is generated from: idlc must accept it.
if command -v idlc >/dev/null; then
  dpkg-deb -x "$deb" "$tmp/idl-root"
  (cd "$tmp" && idlc "$tmp/idl-root/usr/share/bnl-swarm/idl/swarm.idl") ||
    fail "idlc rejects the installed swarm.idl"
  [[ -f "$tmp/swarm.h" && -f "$tmp/swarm.c" ]] || fail "idlc made no swarm.h/swarm.c"
fi

depends=$(dpkg-deb -f "$deb" Depends)
recommends=$(dpkg-deb -f "$deb" Recommends)
echo "deb_test: Depends: $depends"
echo "deb_test: Recommends: $recommends"
for p in libddsc0debian libfcl libyaml-cpp libspdlog libstdc++6 libc6; do
  grep -q "\b$p" <<<"$depends" || fail "Depends lacks $p"
done
grep -q "python3-matplotlib" <<<"$recommends" || fail "Recommends lacks python3-matplotlib"

dpkg-deb -x "$deb" "$tmp/root"
"$tmp/root/usr/bin/swarm" run "$tmp/root/usr/share/bnl-swarm/configs/scenarios/formation_opposite.yaml" \
  --episodes 2 --transport inproc --out "$tmp/run" >"$tmp/run.log" 2>&1 ||
  { cat "$tmp/run.log"; fail "the extracted swarm run failed"; }
rows=$(($(wc -l <"$tmp/run/episodes.csv") - 1))
[[ $rows -eq 2 ]] || fail "episodes.csv has $rows rows, expected 2"
[[ -s "$tmp/run/metrics.json" ]] || fail "no metrics.json"
# The plot script is found under the extracted share/bnl-swarm/tools (when matplotlib is there).
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  compgen -G "$tmp/run/plots/*.png" >/dev/null || { cat "$tmp/run.log"; fail "no plot in plots/"; }
fi
echo "deb_test: ok"
