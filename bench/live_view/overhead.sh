#!/usr/bin/env bash
# What `--watch` costs a run (docs/benchmarks.md, "Live view"): the run's ticks/s
# (metrics.json ticks_per_second) without and with --watch, interleaved pair by pair, medians.
# With --watch a poller (poll.py) fetches /live.json every 100 ms for the whole run, as the live
# page does (the browser's own drawing is the viewer's cost, not the run's).
# Usage: bench/live_view/overhead.sh BUILD_DIR [PAIRS] [TRANSPORT] [EPISODES]
#   defaults: 7 pairs, inproc, 200 episodes of configs/scenarios/formation_opposite.yaml
set -euo pipefail
build=$1
pairs=${2:-7}
transport=${3:-inproc}
episodes=${4:-200}
src=$(cd "$(dirname "$0")/../.." && pwd)
swarm=$build/bin/swarm
scenario=$src/configs/scenarios/formation_opposite.yaml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

tps() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["ticks_per_second"])' "$1"; }

run_plain() {
  "$swarm" run "$scenario" --out "$tmp/plain" --force --transport "$transport" \
    --episodes "$episodes" --progress off >/dev/null
  tps "$tmp/plain/metrics.json"
}

run_watched() {
  rm -f "$tmp/watched/observe.json"
  # The poller starts first and waits for observe.json, so its own start-up is not in the run.
  /usr/bin/python3 "$src/bench/live_view/poll.py" "$tmp/watched" &
  local poller=$!
  sleep 0.5
  "$swarm" run "$scenario" --out "$tmp/watched" --force --transport "$transport" \
    --episodes "$episodes" --progress off --watch --port 0 >/dev/null 2>"$tmp/watch.err"
  wait "$poller"
  tps "$tmp/watched/metrics.json"
}

plain=() watched=()
for ((i = 0; i < pairs; ++i)); do
  # Alternate which goes first, so a trend in the machine's load falls on both alike.
  if ((i % 2 == 0)); then
    plain+=("$(run_plain)"); watched+=("$(run_watched)")
  else
    watched+=("$(run_watched)"); plain+=("$(run_plain)")
  fi
  echo "pair $i: without ${plain[-1]} ticks/s, with --watch ${watched[-1]} ticks/s"
done
/usr/bin/python3 - "${plain[*]}" "${watched[*]}" <<'PY'
import statistics, sys
plain = [float(x) for x in sys.argv[1].split()]
watched = [float(x) for x in sys.argv[2].split()]
p, w = statistics.median(plain), statistics.median(watched)
print(f"median without: {p:.0f} ticks/s; with --watch: {w:.0f} ticks/s; ratio {w / p:.3f} "
      f"(cost {100 * (1 - w / p):.1f} %)")
PY
