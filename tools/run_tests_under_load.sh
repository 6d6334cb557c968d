#!/usr/bin/env bash
# The test suite on a busy machine (issue 21): runs the README's test command while CPU hogs
# spin beside it, and repeats every test until it fails, at most REPEAT times.
#
# Usage: tools/run_tests_under_load.sh [--hogs N] [--hog-nice N] [--repeat N] [--suite CMD]
#          [ctest args...]
#   --hogs N       busy loops beside the suite (default 2: one per core here)
#   --hog-nice N   their niceness (default 0: they compete with the tests as another job's
#                  build would; 19 makes them yield to the tests)
#   --repeat N     ctest --repeat until-fail:N (default 3)
#   --suite CMD    the command run under load (default: bash tools/run_tests.sh, the README's),
#                  given --repeat until-fail:N and the ctest arguments
# Other arguments go to ctest (e.g. -R 'Swarm' to load-test a part). The hogs are stopped by
# their pids when the script ends, however it ends. Exit status: the suite's.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
hogs=2
hog_nice=0
repeat=3
suite="bash $root/tools/run_tests.sh"
ctest_args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --hogs) hogs="$2"; shift 2 ;;
    --hog-nice) hog_nice="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --suite) suite="$2"; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) ctest_args+=("$1"); shift ;;
  esac
done
for value in "$hogs" "$repeat"; do
  [[ "$value" =~ ^[0-9]+$ ]] || { echo "run_tests_under_load.sh: '$value' is not a count" >&2; exit 2; }
done
[[ "$hog_nice" =~ ^-?[0-9]+$ ]] || { echo "run_tests_under_load.sh: --hog-nice '$hog_nice' is not a number" >&2; exit 2; }

hog_pids=()
stop_hogs() {
  local pid
  for pid in "${hog_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${hog_pids[@]}"; do wait "$pid" 2>/dev/null || true; done  # gone, not zombies
}
trap stop_hogs EXIT
for ((i = 0; i < hogs; ++i)); do
  nice -n "$hog_nice" bash -c 'while :; do :; done' &
  hog_pids+=("$!")
done
echo "run_tests_under_load.sh: $hogs CPU hogs at nice $hog_nice (pids ${hog_pids[*]:-none}); every test up to $repeat times"
# shellcheck disable=SC2086  # the suite command is words by design
$suite --repeat "until-fail:$repeat" "${ctest_args[@]}"
