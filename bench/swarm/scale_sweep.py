#!/usr/bin/python3
"""Scaling sweep (issue 9): 4, 16, 64, 256 and 1024 robots (configs/scenarios/scale_N.yaml),
over loopback DDS and in process, lockstep, --policy consensus, a fixed number of episodes of at
most a fixed length per point (the same ticks in every run), with the ddsperf ping/pong round
trip measured before and after as the floor. Points run one after another; each DDS run lives
in a fresh network namespace of its own.

  /usr/bin/python3 bench/swarm/scale_sweep.py [--quick] [--robots 4,16,64,256,1024]
      [--robots-per-process K1,K2,...] [--transports dds,inproc] [--repeats 3] [--out docs]

Writes <out>/benchmarks_scaling.json (every run and the medians), benchmarks_scaling.csv (the
medians) and benchmarks_scaling.png, and prints the markdown table. Needs root for DDS points
(`ip netns`). Every run has a timeout; every process is started here and stopped by pid.

Per point (medians over the repeats):
  ticks/s         metrics.json ticks_per_second (ticks / tick-loop wall time)
  tick p50 / p99  DDS: the world's latency histogram (world_state(k) written -> last command(k)
                  taken); in process RunInproc reports no per-tick times: the mean tick instead
  CPU-us per robot-tick  run: getrusage(RUSAGE_CHILDREN) delta around `swarm run` (orchestrator,
                  world, agents) / (robots x ticks); loop: the tree's
                  CPU sampled from /proc over the tick loop only / (robots x ticks)
  discovery       launch -> the world's readiness barrier passed (world_stats.json)
  RSS             peak over the samples (every --sample-ms) of the sum of VmRSS over the tree,
                  until the tick loop ended
  bytes/tick      the namespace's lo tx_bytes (= rx on loopback) before/after / ticks (run), and
                  over the tick loop only (loop, from /proc/<pid>/net/dev samples)
The runs use a copy of <build>/bin outside the source tree, so `swarm run` finds no
tools/plot_trajectories.py and skips its post-run trajectory plot (orchestrator/report.cpp),
which at 256-1024 robots would take longer than the run and is no part of the runtime.
Exit status: 0 every point measured, 1 a run failed (the others are still written), 2 bad input.
"""

import argparse
import contextlib
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from ddsperf_floor import measure_floor  # noqa: E402
from scale_point import measure_point, robot_count, scenario_k  # noqa: E402
from scale_report import markdown_table, plot, write_csv  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SIZES = (4, 16, 64, 256, 1024)

# Per size and transport: (episodes, max_steps). An episode lasts max_steps ticks unless the
# consensus policy ends it earlier at a collision (a few do at 64 robots); with the fixed seed the
# tick count of a point is the same in every run and for every K. Sized for a tick loop of a few
# seconds over DDS on the code of 2026-12-18 (2 cores); in process more ticks, since a tick costs
# 20-200 times less (the post-run trajectory plot of `swarm run` grows with the ticks too).
PLAN = {
    "full": {
        "dds": {4: (200, 30), 16: (60, 30), 64: (10, 30), 256: (5, 30), 1024: (1, 30)},
        "inproc": {4: (2000, 30), 16: (1000, 30), 64: (500, 30), 256: (40, 30), 1024: (6, 30)},
    },
    "quick": {
        "dds": {4: (40, 30), 16: (15, 30), 64: (3, 30), 256: (2, 30), 1024: (1, 8)},
        "inproc": {4: (400, 30), 16: (200, 30), 64: (100, 30), 256: (20, 30), 1024: (4, 30)},
    },
}
# Runs per point unless --repeats is given: 1024 robots over DDS once, since on the code of
# 2026-12-18 its discovery alone takes 0.5-4 minutes on this machine.
DEFAULT_REPEATS = {"full": 3, "quick": 1}
SINGLE_RUN = {("dds", 1024)}
# Per-run timeout [s] by robots: discovery (26 s at 1024 robots before issue 9's agent loop),
# the ticks, the teardown and the post-run plot, with room for a loaded machine.
TIMEOUT_S = {4: 120, 16: 120, 64: 240, 256: 300, 1024: 600}

NUMERIC = ("processes", "sampled_processes", "episodes", "ticks", "ticks_per_second",
           "mean_tick_us", "wall_s", "loop_start_s", "loop_s", "cpu_s", "sampled_cpu_s",
           "root_cpu_s", "cpu_us_per_robot_tick", "loop_cpu_us_per_robot_tick", "peak_rss_mib",
           "peak_rss_any_mib", "load_before", "tick_p50_us", "tick_p99_us", "discovery_s",
           "held_commands", "lo_tx_bytes", "lo_tx_packets", "lo_rx_bytes", "bytes_per_tick",
           "packets_per_tick", "loop_bytes_per_tick", "loop_packets_per_tick")


def int_list(text, name):
    try:
        values = [int(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{name}: comma-separated integers expected, got '{text}'")
    if any(v < 1 for v in values):
        raise argparse.ArgumentTypeError(f"{name}: every value must be >= 1")
    return values


def parse_args(argv):
    ap = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=__doc__[__doc__.index("Per point"):])
    ap.add_argument("--build", default=os.path.join(REPO, "build"),
                    help="build folder holding bin/swarm (default: %(default)s)")
    ap.add_argument("--out", default=os.path.join(REPO, "docs"),
                    help="folder for benchmarks_scaling.{json,csv,png} (default: %(default)s)")
    ap.add_argument("--quick", action="store_true",
                    help="fewer ticks and one repeat (about 2 minutes)")
    ap.add_argument("--robots", type=lambda t: int_list(t, "--robots"), default=list(SIZES),
                    help="sizes to measure, among 4,16,64,256,1024 (default: all)")
    ap.add_argument("--robots-per-process", type=lambda t: int_list(t, "--robots-per-process"),
                    help="DDS: measure every size once per K (K > robots skipped) instead of "
                         "with the scenario's deployment.robots_per_process")
    ap.add_argument("--transports", default="dds,inproc",
                    help="comma-separated, among dds,inproc (default: %(default)s)")
    ap.add_argument("--repeats", type=int,
                    help="runs per point (default: 3, but 1 for 1024 robots over DDS; --quick 1)")
    ap.add_argument("--sample-ms", type=int, default=150,
                    help="process tree sampling period [ms] (default: %(default)s)")
    ap.add_argument("--discovery-timeout", type=int, default=300,
                    help="DDS: runtime.discovery_timeout_s of every run [s], instead of the "
                         "scenario's 120 s, which 1024 robots can need under load (default: "
                         "%(default)s); each run's timeout grows by as much")
    ap.add_argument("--ddsperf-seconds", type=int, default=5,
                    help="length of each ddsperf measurement (default: %(default)s)")
    args = ap.parse_args(argv)
    bad = [r for r in args.robots if r not in SIZES]
    if bad:
        ap.error(f"--robots: {bad[0]} is not one of {','.join(map(str, SIZES))}")
    args.transports = args.transports.split(",")
    bad = [t for t in args.transports if t not in ("dds", "inproc")]
    if bad or not args.transports:
        ap.error(f"--transports: '{bad[0] if bad else ''}' is not dds or inproc")
    args.repeats_given = args.repeats is not None
    if not args.repeats_given:
        args.repeats = DEFAULT_REPEATS["quick" if args.quick else "full"]
    if args.repeats < 1:
        ap.error("--repeats must be >= 1")
    if not 20 <= args.sample_ms <= 1000:
        ap.error("--sample-ms must be in [20, 1000]")
    if not 1 <= args.discovery_timeout <= 3600:
        ap.error("--discovery-timeout must be in [1, 3600] s")
    if args.ddsperf_seconds < 2:
        ap.error("--ddsperf-seconds must be >= 2")
    args.swarm = os.path.join(args.build, "bin", "swarm")
    if not os.access(args.swarm, os.X_OK):
        ap.error(f"{args.swarm} not found: build the `swarm` target or pass --build")
    if "dds" in args.transports and os.geteuid() != 0:
        ap.error("DDS points need root (`ip netns`); use --transports inproc otherwise")
    return args


def load_scenario(robots):
    path = os.path.join(REPO, "configs", "scenarios", f"scale_{robots}.yaml")
    with open(path) as f:
        config = yaml.safe_load(f)
    if robot_count(config) != robots:
        sys.exit(f"{path}: {robot_count(config)} robots, expected {robots}")
    return config


def points_to_measure(args):
    """(robots, transport, K, config) in the order they run: small sizes first."""
    todo = []
    for robots in args.robots:
        config = load_scenario(robots)
        for transport in args.transports:
            if transport == "inproc":
                todo.append((robots, transport, robots, config))
                continue
            ks = args.robots_per_process or [scenario_k(config)]
            todo += [(robots, transport, k, config) for k in ks if k <= robots]
    return todo


def median_point(runs):
    good = [r for r in runs if "error" not in r]
    if not good:
        return None
    point = {k: good[0][k] for k in ("robots", "transport", "k", "network_isolation")
             if k in good[0]}
    for key in NUMERIC:
        values = [r[key] for r in good if r.get(key) is not None]
        point[key] = statistics.median(values) if values else None
    point["runs"] = len(good)
    point["failed_runs"] = len(runs) - len(good)
    return point


@contextlib.contextmanager
def staged_binaries(build):
    """A private copy of the swarm executables; yields the path of its `swarm`."""
    stage = tempfile.mkdtemp(prefix="bnl-scale-bin-")
    try:
        bin_dir = os.path.join(stage, "stage", "bin")  # ../../tools: inside `stage`, absent
        os.makedirs(bin_dir)
        for name in ("swarm", "swarm-world", "swarm-agent", "swarm-learner"):
            if os.path.exists(os.path.join(build, "bin", name)):
                shutil.copy2(os.path.join(build, "bin", name), bin_dir)
        yield os.path.join(bin_dir, "swarm")
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def git_commit():
    r = subprocess.run(["git", "-C", REPO, "log", "-1", "--format=%h %cs %s"],
                       capture_output=True, text=True)
    return r.stdout.strip() or None


def main(argv):
    args = parse_args(argv)
    mode = "quick" if args.quick else "full"
    period_s = args.sample_ms / 1000.0
    started = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    load_start = os.getloadavg()
    todo = points_to_measure(args)
    floors = []
    if "dds" in args.transports:
        floors.append(measure_floor(args.ddsperf_seconds, "ddsperf-before"))
        print(f"ddsperf floor: {floors[-1]}", flush=True)
    runs = []
    with staged_binaries(args.build) as swarm:
        failed = measure_all(args, mode, todo, swarm, period_s, runs)
    if "dds" in args.transports:
        floors.append(measure_floor(args.ddsperf_seconds, "ddsperf-after"))
        print(f"ddsperf floor: {floors[-1]}", flush=True)
    write_outputs(args, mode, started, load_start, floors, runs)
    return 1 if failed else 0


def measure_all(args, mode, todo, swarm, period_s, runs):
    """Runs every point in turn, appending each run's figures to `runs`; True if one failed."""
    failed = False
    for i, (robots, transport, k, config) in enumerate(todo):
        episodes, max_steps = PLAN[mode][transport][robots]
        group = []
        single = not args.repeats_given and (transport, robots) in SINGLE_RUN
        for rep in range(1 if single else args.repeats):
            timeout_s = TIMEOUT_S[robots] + args.discovery_timeout
            r = measure_point(swarm, config, transport, k, episodes, max_steps, timeout_s,
                              period_s, tag=f"{i}-{rep}",
                              discovery_timeout_s=args.discovery_timeout)
            r.update({"robots": robots, "transport": transport, "k": k, "repeat": rep})
            group.append(r)
            if "error" in r:
                failed = True
                print(f"{robots} robots {transport} K={k} rep {rep}: FAILED {r['error']}",
                      file=sys.stderr, flush=True)
            else:
                print(f"{robots} robots {transport} K={k} rep {rep}: "
                      f"{r['ticks_per_second']:.1f} ticks/s, {r['ticks']} ticks, "
                      f"CPU {r['cpu_us_per_robot_tick']:.1f} us/robot-tick, "
                      f"RSS {r['peak_rss_mib']:.0f} MiB, wall {r['wall_s']:.1f} s, "
                      f"load {r['load_before']:.1f}", flush=True)
        runs += group
    return failed


def write_outputs(args, mode, started, load_start, floors, runs):
    groups = {}
    for r in runs:
        groups.setdefault((r["robots"], r["transport"], r["k"]), []).append(r)
    points = [p for p in (median_point(g) for g in groups.values()) if p]
    good_floors = [f for f in floors if f]
    floor = ({"rtt_p50_us": statistics.median(f["rtt_p50_us"] for f in good_floors),
              "rtt_p99_us": statistics.median(f["rtt_p99_us"] for f in good_floors),
              "measurements": good_floors} if good_floors else None)
    summary = {
        "started": started,
        "finished": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "mode": mode,
        "repeats": args.repeats,
        "argv": sys.argv[1:],
        "commit": git_commit(),
        "cores": os.cpu_count(),
        "load_average_start": load_start,
        "load_average_end": os.getloadavg(),
        "ddsperf_floor": floor,
        "points": points,
        "runs": runs,
    }
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "benchmarks_scaling.json"), "w") as f:
        json.dump(summary, f, indent=1)
    write_csv(os.path.join(args.out, "benchmarks_scaling.csv"), points)
    plot(os.path.join(args.out, "benchmarks_scaling.png"), points, floor)
    print(markdown_table(points, floor))
    print(f"load average (1/5/15 min): start {load_start[0]:.1f}/{load_start[1]:.1f}/"
          f"{load_start[2]:.1f}, end {summary['load_average_end'][0]:.1f}/"
          f"{summary['load_average_end'][1]:.1f}/{summary['load_average_end'][2]:.1f}")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
