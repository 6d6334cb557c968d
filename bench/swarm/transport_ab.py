#!/usr/bin/python3
"""Issue 23, the tick and the transport: two builds of bnl-swarm (`--old`, `--new`: folders
holding swarm, swarm-world, swarm-agent) measured interleaved, round by round, in one session.

Per round, in this order:
  - the `ddsperf` ping/pong round trip (ddsperf_floor.py: loopback namespace, cores awake as the
    runs beside it keep them);
  - the 4-robot lockstep tick: formation_opposite, --policy scripted, over DDS, with the config's
    deployment (one agent process per robot) and with all 4 robots in one agent process
    (deployment.robots_per_process: 4); tick p50 / p99 from logs/world_stats.json (world_state(k)
    written to the last command(k) taken);
  - scale_64 / scale_256 / scale_1024 (their own K), --policy consensus, over DDS: ticks/s,
    discovery, bytes and packets on `lo` per tick (scale_point.py, each run in a namespace of
    its own), and the same config in process (new build) for the DDS / in-process ratio.
Old and new alternate within a round (the order flips every round). Medians over rounds.
`--parts scale` leaves out the ddsperf floor and the 4-robot tick (the world_state shard
measurements, issue 23 item 4). Needs root (network namespaces). Bounded: every run has a
timeout.

  /usr/bin/python3 bench/swarm/transport_ab.py --old /tmp/base/bin --new build/bin \\
      [--rounds 3] [--tick-episodes 100] [--scale-episodes 3] [--robots 64,256,1024] \\
      [--parts tick,scale]
"""

import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile

import yaml

from ddsperf_floor import measure_floor
from net_namespace import lo_delta, loopback_namespace
from scale_point import measure_point

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def tick_point(bin_dir, k, episodes, tag):
    """{'p50_us', 'p99_us', 'ticks_per_second', 'packets_per_tick', 'wakeups_per_tick',
    'preemptions_per_tick', 'held'} of one 4-robot run, or {'error': ...}. Wake-ups are the
    voluntary context switches of every thread of the run (orchestrator, world, agents: each
    time a thread blocked, to be woken later), preemptions the involuntary ones, both from
    getrusage(RUSAGE_CHILDREN) around the run (startup and discovery included)."""
    with open(os.path.join(REPO, "configs/scenarios/formation_opposite.yaml")) as f:
        config = yaml.safe_load(f)
    config.setdefault("runtime", {})["network_isolation"] = "off"  # the namespace below is its own
    if k > 1:
        config.setdefault("deployment", {})["robots_per_process"] = k
    tmp = tempfile.mkdtemp(prefix="bnl-tick-")
    try:
        path = os.path.join(tmp, "config.yaml")
        with open(path, "w") as f:
            yaml.safe_dump(config, f, sort_keys=False)
        run = os.path.join(tmp, "run")
        argv = [os.path.join(bin_dir, "swarm"), "run", path, "--out", run, "--transport", "dds",
                "--policy", "scripted", "--episodes", str(episodes), "--progress", "off"]
        with loopback_namespace(tag) as ns:
            before = ns.lo_counters()
            usage = resource.getrusage(resource.RUSAGE_CHILDREN)
            try:
                r = subprocess.run(ns.command(argv), capture_output=True, text=True,
                                   timeout=300)
            except subprocess.TimeoutExpired:
                return {"error": "timed out"}
            lo = lo_delta(before, ns.lo_counters())
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
        if r.returncode != 0:
            return {"error": f"exit {r.returncode}: {r.stderr.strip()[-300:]}"}
        with open(os.path.join(run, "logs", "world_stats.json")) as f:
            s = json.load(f)
        ticks = s["metrics"]["ticks"]
        return {"p50_us": s["tick_latency_p50_us"], "p99_us": s["tick_latency_p99_us"],
                "ticks_per_second": s["ticks_per_second"], "held": s["held_commands"],
                "packets_per_tick": lo["tx_packets"] / ticks,
                "wakeups_per_tick": (after.ru_nvcsw - usage.ru_nvcsw) / ticks,
                "preemptions_per_tick": (after.ru_nivcsw - usage.ru_nivcsw) / ticks}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def scale_config(robots):
    with open(os.path.join(REPO, f"configs/scenarios/scale_{robots}.yaml")) as f:
        return yaml.safe_load(f)


def median(points, key):
    values = [p[key] for p in points if "error" not in p and p.get(key) is not None]
    return statistics.median(values) if values else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--old", required=True, help="folder of the baseline build's binaries")
    ap.add_argument("--new", required=True, help="folder of the new build's binaries")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--tick-episodes", type=int, default=100)
    ap.add_argument("--scale-episodes", type=int, default=3)
    ap.add_argument("--robots", default="64,256,1024", help="scale points, comma-separated")
    ap.add_argument("--json", help="write every run's figures here")
    ap.add_argument("--parts", default="tick,scale",
                    help="what to measure, comma-separated: tick (the ddsperf floor and the "
                         "4-robot tick), scale (the scale points)")
    a = ap.parse_args()
    parts = set(a.parts.split(","))
    if not parts or not parts <= {"tick", "scale"}:
        ap.error(f"--parts: {a.parts!r} is not a list of tick, scale")
    builds = {"old": os.path.abspath(a.old), "new": os.path.abspath(a.new)}
    sizes = [int(x) for x in a.robots.split(",") if x] if "scale" in parts else []
    runs = {"rtt": [], "tick": {}, "scale": {}, "inproc": {}}
    for rnd in range(a.rounds):
        order = ["old", "new"] if rnd % 2 == 0 else ["new", "old"]
        floor = measure_floor(5, f"r{rnd}") if "tick" in parts else None
        runs["rtt"].append(floor or {})
        runs.setdefault("load", []).append(os.getloadavg()[0])
        print(f"round {rnd}: load {os.getloadavg()[0]:.1f}, ddsperf {floor}", file=sys.stderr)
        for k in (1, 4) if "tick" in parts else ():
            for b in order:
                p = tick_point(os.path.join(builds[b]), k, a.tick_episodes, f"t{rnd}{b}{k}")
                runs["tick"].setdefault(f"{b} k{k}", []).append(p)
                print(f"  tick {b} K={k}: {p}", file=sys.stderr)
        for n in sizes:
            config = scale_config(n)
            k = int(config.get("deployment", {}).get("robots_per_process", 1))
            for b in order:
                p = measure_point(os.path.join(builds[b], "swarm"), config, "dds", k,
                                  a.scale_episodes, 10**6, 900, 0.5, f"s{rnd}{b}{n}")
                runs["scale"].setdefault(f"{b} {n}", []).append(p)
                p["load"] = os.getloadavg()[0]
                print(f"  scale {n} {b}: " + json.dumps({key: p.get(key) for key in (
                    "ticks_per_second", "discovery_s", "bytes_per_tick", "packets_per_tick",
                    "held_commands", "error")}), file=sys.stderr)
            p = measure_point(os.path.join(builds["new"], "swarm"), config, "inproc", k,
                              a.scale_episodes, 10**6, 900, 0.5, f"i{rnd}{n}")
            runs["inproc"].setdefault(str(n), []).append(p)
            print(f"  inproc {n}: {p.get('ticks_per_second')}", file=sys.stderr)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(runs, f, indent=1)
    rtts = [r["rtt_p50_us"] for r in runs["rtt"] if r]
    rtt = statistics.median(rtts) if rtts else None
    if "tick" in parts:
        rtt_text = f"{rtt:.1f}" if rtt is not None else "-"
        print(f"ddsperf round trip p50 (median of {len(rtts)}): {rtt_text} us\n")
        print("| round (load, RTT) | K | old p50 / p99 us | new p50 / p99 us "
              "| old / new p50 in RTTs | old / new packets/tick | old / new wake-ups/tick |")
        print("|---|---|---|---|---|---|---|")
        for rnd in range(a.rounds):
            r = runs["rtt"][rnd].get("rtt_p50_us")
            for k in (1, 4):
                o, n = runs["tick"][f"old k{k}"][rnd], runs["tick"][f"new k{k}"][rnd]
                if "error" in o or "error" in n:
                    print(f"| {rnd} | {k} | {o.get('error', '')} | {n.get('error', '')} | | | |")
                    continue
                ratio = f"{o['p50_us'] / r:.1f} / {n['p50_us'] / r:.1f}" if r else "-"
                r_text = f"{r:.1f}" if r else "-"
                print(f"| {rnd} ({runs['load'][rnd]:.1f}, {r_text} us) | {k} "
                      f"| {o['p50_us']:.0f} / {o['p99_us']:.0f} "
                      f"| {n['p50_us']:.0f} / {n['p99_us']:.0f} "
                      f"| {ratio} | {o['packets_per_tick']:.1f} / {n['packets_per_tick']:.1f} "
                      f"| {o['wakeups_per_tick']:.1f} / {n['wakeups_per_tick']:.1f} |")
        print()
        print("| 4-robot tick | build | p50 us | p99 us | p50 / RTT | ticks/s | packets/tick "
              "| wake-ups/tick | preemptions/tick |")
        print("|---|---|---|---|---|---|---|---|---|")
        for k in (1, 4):
            for b in ("old", "new"):
                pts = runs["tick"][f"{b} k{k}"]
                p50 = median(pts, "p50_us")
                if p50 is None:
                    print(f"| K = {k} | {b} | failed: {pts[0].get('error')} | | | | | | |")
                    continue
                ratio = f"{p50 / rtt:.1f}" if rtt else "-"
                print(f"| K = {k} | {b} | {p50:.0f} | {median(pts, 'p99_us'):.0f} | {ratio} | "
                      f"{median(pts, 'ticks_per_second'):.0f} "
                      f"| {median(pts, 'packets_per_tick'):.1f} "
                      f"| {median(pts, 'wakeups_per_tick'):.1f} "
                      f"| {median(pts, 'preemptions_per_tick'):.1f} |")
    print("\n| robots | build | DDS ticks/s | in-process ticks/s | DDS / in-process | discovery s "
          "| median per-round share | bytes/tick | packets/tick | held | load |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for n in sizes:
        inproc = median(runs["inproc"][str(n)], "ticks_per_second")
        for b in ("old", "new"):
            pts = runs["scale"][f"{b} {n}"]
            tps = median(pts, "ticks_per_second")
            if tps is None:
                print(f"| {n} | {b} | failed: {pts[0].get('error')} | | | | | | |")
                continue
            # Each round's DDS run over that round's in-process run.
            shares = [d["ticks_per_second"] / i["ticks_per_second"]
                      for d, i in zip(pts, runs["inproc"][str(n)])
                      if "error" not in d and "error" not in i and i.get("ticks_per_second")]
            share = f"{100 * statistics.median(shares):.1f} %" if shares else "-"
            print(f"| {n} | {b} | {tps:.1f} | {inproc:.0f} | {100 * tps / inproc:.1f} % | "
                  f"{median(pts, 'discovery_s'):.2f} | {share} | "
                  f"{median(pts, 'bytes_per_tick'):.0f} | "
                  f"{median(pts, 'packets_per_tick'):.0f} | {median(pts, 'held_commands'):.0f} | "
                  f"{median(pts, 'load'):.1f} |")


if __name__ == "__main__":
    main()
