# Shared by the script tests of tests/package (source it after setting `script`): a temporary
# folder `tmp` removed on exit, a failure count, and
#   fail MESSAGE                     counts a failure and prints it;
#   expect STATUS PATTERN ARGS...    bash "$script" ARGS exits with STATUS and its output
#                                    (stdout and stderr) matches the extended regex PATTERN;
#   finish NAME                      exits 1 with the count if anything failed, else 0.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

expect() {
  local want=$1 pattern=$2
  shift 2
  local got=0
  bash "$script" "$@" >"$tmp/out" 2>&1 || got=$?
  if [[ $got -ne $want ]] || ! grep -qE -- "$pattern" "$tmp/out"; then
    fail "$(basename "$script") $* -> exit $got (want $want), output:"
    sed 's/^/  | /' "$tmp/out" >&2
  fi
}

finish() {
  if [[ $failures -gt 0 ]]; then
    echo "$1: $failures failed"
    exit 1
  fi
  echo "$1: all checks passed"
  exit 0
}
