#!/usr/bin/env bash
# tools/reproduce.sh's argument handling (no experiment runs): --help, an unknown figure or
# option (exit 2 with the list of figures), a missing figure, two figures, and a foreign --out
# folder that is never emptied.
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

finish reproduce_args_test
