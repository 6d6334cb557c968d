#!/usr/bin/env bash
# tools/run_tests_under_load.sh without the real suite: --help, bad counts (exit 2), the hogs
# really spin while the suite runs, the suite's exit status and arguments pass through, and no
# hog outlives the script (a stand-in suite records their pids).
# Usage: under_load_test.sh SOURCE_DIR
set -uo pipefail
script="$1/tools/run_tests_under_load.sh"
source "$(dirname "$0")/script_checks.sh"

expect 0 "Usage: tools/run_tests_under_load.sh" --help
expect 2 "'x' is not a count" --hogs x
expect 2 "--hog-nice 'y' is not a number" --hog-nice y

# The stand-in suite: lists the hogs' pids (children of its parent shell) and their state, and
# exits with the status given in its first argument.
cat >"$tmp/suite.sh" <<'SUITE'
status=$1; shift
echo "args: $*"
sleep 0.3  # lets the hogs start spinning
ps -o pid=,stat=,args= --ppid "$PPID" | grep 'while :; do :; done' | grep -v grep
exit "$status"
SUITE
expect 0 "args: --repeat until-fail:3 -R Foo" --hogs 2 --suite "bash $tmp/suite.sh 0" -R Foo
hogs=$(grep -c 'while :; do' "$tmp/out")
[[ $hogs -eq 2 ]] || fail "want 2 hogs running beside the suite, saw $hogs"
expect 7 "until-fail:5" --hogs 1 --repeat 5 --suite "bash $tmp/suite.sh 7"
for pid in $(awk '/while :; do/ {print $1}' "$tmp/out"); do
  if kill -0 "$pid" 2>/dev/null; then
    fail "hog $pid outlived the script"
    kill "$pid"
  fi
done
finish under_load_test
