#!/usr/bin/env bash
# Installs the `development` component (core headers, static libraries, CMake package) of BUILD
# into a temporary prefix, builds tests/package/consumer against it from a copy outside the source
# tree, runs it and checks the posterior it prints. Nothing outside the temporary folder changes.
# Usage: install_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" --component development >"$tmp/install.log"
# lib/, or lib/<multiarch>/ when the build was configured with the prefix /usr.
libdir=$(dirname "$(find "$tmp/prefix" -name libbnl_core_math.a -print -quit)")
for f in include/bnl_swarm/core/math/bayes_linreg.hpp include/bnl_swarm/core/formation/scenario.hpp \
         "${libdir#"$tmp/prefix/"}"/libbnl_core_formation.a \
         "${libdir#"$tmp/prefix/"}"/cmake/bnl_swarm/bnl_swarmConfig.cmake \
         "${libdir#"$tmp/prefix/"}"/cmake/bnl_swarm/bnl_swarmConfigVersion.cmake \
         "${libdir#"$tmp/prefix/"}"/cmake/bnl_swarm/bnl_swarmTargets.cmake; do
  [[ -f "$tmp/prefix/$f" ]] || fail "missing $f in the installed prefix"
done
# The exported package must not point back into the build or source tree.
if grep -rl -e "$src" -e "$build" "$libdir/cmake" >/dev/null; then
  fail "the installed CMake package refers to the source or build tree"
fi

cp -r "$src/tests/package/consumer" "$tmp/consumer"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
generator=()
if command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake -S "$tmp/consumer" -B "$tmp/consumer-build" "${generator[@]}" "${launcher[@]}" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$tmp/prefix" >"$tmp/configure.log" ||
  { cat "$tmp/configure.log"; fail "the consumer project does not configure"; }
cmake --build "$tmp/consumer-build" >"$tmp/build.log" ||
  { cat "$tmp/build.log"; fail "the consumer project does not build"; }
"$tmp/consumer-build/fit_line" >"$tmp/out.txt" || fail "the consumer program failed"
cat "$tmp/out.txt"

# True weights 2, -3, 0.5, noise variance 0.01 (the NIG prior b0 = a0 = 6 pulls the expected
# noise variance up to about 0.03 at n = 500); the epistemic variance at one point is small.
awk '
  function near(v, want, tol) { return v >= want - tol && v <= want + tol }
  $1 == "w0" { ok += near($2, 2.0, 0.05) }
  $1 == "w1" { ok += near($2, -3.0, 0.05) }
  $1 == "bias" { ok += near($2, 0.5, 0.05) }
  $1 == "noise_variance" { ok += ($2 > 0.005 && $2 < 0.06) }
  $1 == "zeta2" { ok += ($2 > 0 && $2 < 0.05) }
  END { exit ok == 5 ? 0 : 1 }' "$tmp/out.txt" || fail "the consumer printed an unexpected posterior"
echo "install_test: ok"
