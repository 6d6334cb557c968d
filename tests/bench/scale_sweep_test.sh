#!/usr/bin/env bash
# bench/swarm/scale_sweep.py: --help, bad arguments (exit 2, nothing written), and a --quick run
# of 4 robots (over DDS as root, else in process only) whose output must hold the figures: the
# fixed tick count (40 episodes x 30 steps over DDS, 400 x 30 in process), CPU time that includes
# the agents and the world (the rusage figure agrees with the per-process /proc samples and far
# exceeds the orchestrator's own), loopback bytes, RSS, the ddsperf floor and the plot, and no
# network namespace left behind.
# Usage: scale_sweep_test.sh SOURCE_DIR BINARY_DIR
set -uo pipefail
script="$1/bench/swarm/scale_sweep.py"
build="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# expect STATUS PATTERN ARGS...: the script exits with STATUS and its output matches PATTERN.
expect() {
  local want=$1 pattern=$2
  shift 2
  local got=0
  /usr/bin/python3 "$script" --build "$build" --out "$tmp/bad" "$@" >"$tmp/out" 2>&1 || got=$?
  if [[ $got -ne $want ]] || ! grep -qE -- "$pattern" "$tmp/out"; then
    fail "scale_sweep.py $* -> exit $got (want $want), output:"
    sed 's/^/  | /' "$tmp/out" >&2
  fi
}

expect 0 "Exit status: 0 every point measured" --help
expect 2 "--robots: 5 is not one of 4,16,64,256,1024" --robots 5
expect 2 "--robots: comma-separated integers expected" --robots 4,x
expect 2 "--robots-per-process: every value must be >= 1" --robots-per-process 0
expect 2 "--transports: 'tcp' is not dds or inproc" --transports dds,tcp
expect 2 "--repeats must be >= 1" --repeats 0
expect 2 "/nonexistent/bin/swarm not found" --build /nonexistent
[[ -e "$tmp/bad" ]] && fail "a rejected command wrote its --out folder"

transports=inproc
[[ $(id -u) -eq 0 ]] && transports=dds,inproc
# The 4-robot DDS tick loop lasts about 0.2 s: sampled every 150 ms (the default) it can fall
# between two samples and show no loopback bytes (2 of 3 runs on 2026-12-24); every 20 ms it
# spans about 10.
if ! /usr/bin/python3 "$script" --build "$build" --out "$tmp/run" --quick --robots 4 \
    --transports "$transports" --ddsperf-seconds 2 --sample-ms 20 >"$tmp/run.log" 2>&1; then
  fail "the --quick run failed:"
  sed 's/^/  | /' "$tmp/run.log" >&2
else
  /usr/bin/python3 - "$tmp/run" "$transports" <<'PY' || failures=$((failures + 1))
import json, os, sys
out, transports = sys.argv[1], sys.argv[2].split(",")
s = json.load(open(os.path.join(out, "benchmarks_scaling.json")))
points = {p["transport"]: p for p in s["points"]}
errors = []
def check(ok, what):
    if not ok:
        errors.append(what)
for t in transports:
    p = points.get(t)
    if p is None:
        errors.append(f"no {t} point")
        continue
    check(p["ticks"] == (1200 if t == "dds" else 12000), f"{t}: {p['ticks']} ticks")
    check(p["ticks_per_second"] > 0 and p["cpu_us_per_robot_tick"] > 0, f"{t}: no rate or CPU")
    # The /proc samples (bench/swarm/process_probe.py) miss what each process spends after the
    # last one before it exits: at most a sampling period on every core. With the default
    # 150 ms, 0.54 s by rusage against 0.38 s sampled was seen on a loaded machine; the bound
    # keeps that margin at 20 ms. Samples can never exceed rusage by more than rounding.
    missable = 0.15 * (os.cpu_count() or 1) + 0.05
    check(p["cpu_s"] - missable <= p["sampled_cpu_s"] <= 1.05 * p["cpu_s"] + 0.05,
          f"{t}: rusage {p['cpu_s']} s vs sampled {p['sampled_cpu_s']} s")
    check(0 < p["loop_cpu_us_per_robot_tick"] < p["cpu_us_per_robot_tick"], f"{t}: loop CPU")
    check(p["peak_rss_mib"] > 1, f"{t}: RSS {p['peak_rss_mib']}")
if "dds" in points:
    p = points["dds"]
    check(p["cpu_s"] > 3 * p["root_cpu_s"], f"dds: CPU {p['cpu_s']} s is mostly the orchestrator's")
    check(p["sampled_processes"] >= 6, f"dds: {p['sampled_processes']} processes seen")
    check(p["bytes_per_tick"] > 0 and p["loop_bytes_per_tick"] > 0, "dds: no loopback bytes")
    check(p["lo_tx_bytes"] == p["lo_rx_bytes"], "dds: lo tx != rx")
    check(p["discovery_s"] > 0 and p["tick_p99_us"] >= p["tick_p50_us"] > 0, "dds: latency")
    check(s["ddsperf_floor"] and s["ddsperf_floor"]["rtt_p50_us"] > 0, "no ddsperf floor")
check(os.path.getsize(os.path.join(out, "benchmarks_scaling.png")) > 10000, "no plot")
check(len(open(os.path.join(out, "benchmarks_scaling.csv")).readlines()) == 1 + len(transports),
      "csv rows")
for e in errors:
    print("FAIL:", e, file=sys.stderr)
sys.exit(1 if errors else 0)
PY
fi
if [[ $(id -u) -eq 0 ]] && ip netns list | grep -q "bnl-scale-"; then
  fail "a bnl-scale- network namespace was left behind"
fi

[[ $failures -eq 0 ]] && echo "scale_sweep_test: ok"
exit $((failures > 0))
