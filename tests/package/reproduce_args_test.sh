#!/usr/bin/env bash
# tools/reproduce.sh's argument handling (no experiment runs): --help, an unknown figure or
# option (exit 2 with the list of figures), a missing figure, two figures, a foreign --out
# folder that is never emptied, and --no-build with and without the programs it needs.
# Usage: reproduce_args_test.sh SOURCE_DIR
set -uo pipefail
script="$1/tools/reproduce.sh"
source "$(dirname "$0")/script_checks.sh"

list="figures: fig2, fig3, fig4, fig5, fig6, fig7"
expect 0 "Usage: tools/reproduce.sh FIGURE \[--quick\]" --help
expect 0 "Exit status: 0 done" -h
expect 2 "unknown figure 'fig9' \($list" fig9
expect 2 "unknown option '--fast' \($list" fig2 --fast
expect 2 "which figure\? \($list" --quick
expect 2 "one figure at a time" fig2 fig7
expect 2 "--out needs a folder" fig2 --out

mkdir -p "$tmp/mine"
echo keep >"$tmp/mine/notes.txt"
expect 2 "holds files this script did not write" fig2 --quick --out "$tmp/mine"
[[ -f "$tmp/mine/notes.txt" ]] || fail "a foreign --out folder was emptied"

# --no-build: a build folder without the figure's programs is refused before --out is touched;
# one with them is used as it is (a stub bnl-bench that fails: nothing is built, the stub runs).
BNL_BUILD_DIR="$tmp/empty" expect 2 "--no-build: no $tmp/empty/bin/swarm" fig7 --no-build \
  --out "$tmp/out7"
[[ ! -e "$tmp/out7" ]] || fail "--no-build without the programs created --out"
mkdir -p "$tmp/stub/bin"
printf '#!/bin/sh\necho "stub bnl-bench ran"; exit 1\n' >"$tmp/stub/bin/bnl-bench"
chmod +x "$tmp/stub/bin/bnl-bench"
BNL_BUILD_DIR="$tmp/stub" expect 1 "using the programs in $tmp/stub/bin as they are" fig2 --quick \
  --no-build --out "$tmp/out2"
grep -q "stub bnl-bench ran" "$tmp/out" || fail "--no-build did not run the build folder's bnl-bench"
[[ ! -e "$tmp/out2/build.log" ]] || fail "--no-build still built (build.log)"

finish reproduce_args_test
