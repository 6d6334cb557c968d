#!/usr/bin/env bash
# tools/reproduce.sh's argument handling (no experiment runs): --help, an unknown figure or
# option (exit 2 with the list of figures), a missing figure, two figures, and a foreign --out
# folder that is never emptied.
# Usage: reproduce_args_test.sh SOURCE_DIR
set -uo pipefail
script="$1/tools/reproduce.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

# expect STATUS PATTERN ARGS...: the script exits with STATUS and its output matches PATTERN.
expect() {
  local want=$1 pattern=$2
  shift 2
  local got=0
  bash "$script" "$@" >"$tmp/out" 2>&1 || got=$?
  if [[ $got -ne $want ]] || ! grep -qE -- "$pattern" "$tmp/out"; then
    echo "FAIL: reproduce.sh $* -> exit $got (want $want), output:" >&2
    sed 's/^/  | /' "$tmp/out" >&2
    failures=$((failures + 1))
  fi
}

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
[[ -f "$tmp/mine/notes.txt" ]] || { echo "FAIL: a foreign --out folder was emptied" >&2; failures=$((failures + 1)); }

[[ $failures -eq 0 ]] && echo "reproduce_args_test: ok"
exit $((failures > 0))
