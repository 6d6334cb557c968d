#!/usr/bin/python3
"""Swarm scaling benchmark (issue 3): ticks per second, tick latency p50/p99 and discovery time
for 4 (the Fig. 7 scenarios), 16, 32 and 64 agent processes over loopback DDS, the same
scenarios in process, and the `ddsperf` ping/pong round trip measured in the same session as
the floor of one DDS request/response on this machine.

Writes <docs>/benchmarks_swarm.md (tables) and <docs>/benchmarks_swarm.png (scaling plot).
Bounded: every run has a timeout and every process is started and stopped by this script.

  /usr/bin/python3 bench/swarm/scaling.py --build build [--repeats 2] [--docs docs]

With --robots-per-process K1,K2,... it measures one scenario (--scenario, default scale_64)
over DDS once per K (deployment.robots_per_process, issue 9) and prints a markdown table of
discovery time, ticks/s and tick latency per K instead (nothing is written into docs):

  /usr/bin/python3 bench/swarm/scaling.py --robots-per-process 1,4,8,16,64 --repeats 3
"""

import argparse
import contextlib
import fcntl
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# (label, agents, scenario file, episodes). Episodes are chosen so that each run has a few
# hundred ticks at least; the consensus policy ends the Fig. 7 episodes at the first collision.
CASES = [
    ("formation_opposite", 4, "configs/scenarios/formation_opposite.yaml", 20),
    ("formation_side", 4, "configs/scenarios/formation_side.yaml", 20),
    ("formation_spread", 4, "configs/scenarios/formation_spread.yaml", 20),
    ("scale_16", 16, "configs/scenarios/scale_16.yaml", 4),
    ("scale_32", 32, "configs/scenarios/scale_32.yaml", 3),
    ("scale_64", 64, "configs/scenarios/scale_64.yaml", 2),
]

# Same loopback-only rules as idl/cyclone_config.cpp for a small run (DDS.md).
DDSPERF_XML = (
    '<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface address="127.0.0.1"/>'
    "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>10"
    '</MaxAutoParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery>'
    "</Domain></CycloneDDS>"
)


@contextlib.contextmanager
def claim_domain(first=150):
    """The same flock claim as idl/domain_claim.cpp, so ddsperf never shares a run's domain."""
    for domain in range(first, 231):
        f = open(f"/tmp/bnl-swarm-domain-{domain}.lock", "a+")
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            continue
        try:
            yield domain
        finally:
            f.close()
        return
    raise RuntimeError("no free DDS domain id")


def ddsperf_floor(seconds=4):
    """Median and p99 round trip [us] of ddsperf ping/pong (12-byte samples, waitset)."""
    if shutil.which("ddsperf") is None:
        return None
    env = dict(os.environ, CYCLONEDDS_URI=DDSPERF_XML)
    with claim_domain() as domain:
        pong = subprocess.Popen(
            ["ddsperf", "-i", str(domain), "-D", str(seconds + 2), "pong", "waitset"],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            out = subprocess.run(
                ["ddsperf", "-i", str(domain), "-D", str(seconds), "ping", "waitset"],
                env=env, capture_output=True, text=True, timeout=seconds + 20).stdout
        finally:
            pong.kill()
            pong.wait()
    p50, p99 = [], []
    for m in re.finditer(r"50% ([0-9.]+)us .* 99% ([0-9.]+)us", out):
        p50.append(float(m.group(1)))
        p99.append(float(m.group(2)))
    if not p50:
        return None
    return {"p50_us": statistics.median(p50), "p99_us": statistics.median(p99)}


def swarm_run(swarm, config, episodes, transport, timeout, robots_per_process=None):
    out = tempfile.mkdtemp(prefix=f"bnl-bench-{transport}-")
    try:
        if robots_per_process is not None:  # the scenario with a deployment section added
            with open(config) as f:
                text = f.read()
            config = os.path.join(out, "config_k.yaml")
            with open(config, "w") as f:
                f.write(text + f"\ndeployment:\n  robots_per_process: {robots_per_process}\n")
            out = os.path.join(out, "run")
        load = os.getloadavg()[0]
        t0 = time.monotonic()
        r = subprocess.run(
            [swarm, "run", config, "--out", out, "--episodes", str(episodes), "--transport",
             transport, "--policy", "consensus", "--progress", "off"],
            capture_output=True, text=True, timeout=timeout)
        wall = time.monotonic() - t0
        if r.returncode != 0:
            print(f"  {transport} run of {config} failed ({r.returncode}): {r.stderr.strip()}",
                  file=sys.stderr)
            return None
        with open(os.path.join(out, "metrics.json")) as f:
            m = json.load(f)
        m["load_before"] = load
        m["wall_total_s"] = wall
        return m
    finally:
        shutil.rmtree(out if robots_per_process is None else os.path.dirname(out),
                      ignore_errors=True)


def median_of(runs, key, sub=None):
    values = [(r[sub][key] if sub else r[key]) for r in runs]
    return statistics.median(values)


def measure(swarm, repeats):
    rows = []
    for label, agents, config, episodes in CASES:
        path = os.path.join(REPO, config)
        if not os.path.exists(path):
            print(f"skip {label}: {config} missing", file=sys.stderr)
            continue
        dds, inproc = [], []
        for rep in range(repeats):
            m = swarm_run(swarm, path, episodes, "dds", timeout=600)
            if m:
                dds.append(m)
            m = swarm_run(swarm, path, episodes, "inproc", timeout=300)
            if m:
                inproc.append(m)
            print(f"{label} rep {rep}: dds {dds[-1]['ticks_per_second'] if dds else 'fail'} "
                  f"ticks/s, inproc {inproc[-1]['ticks_per_second'] if inproc else 'fail'}",
                  flush=True)
        if not dds or not inproc:
            continue
        rows.append({
            "label": label,
            "agents": agents,
            "ticks": median_of(dds, "ticks"),
            "dds_tps": median_of(dds, "ticks_per_second"),
            "dds_tps_max": max(r["ticks_per_second"] for r in dds),
            "p50_us": median_of(dds, "tick_latency_p50_us", "dds"),
            "p99_us": median_of(dds, "tick_latency_p99_us", "dds"),
            "discovery_s": median_of(dds, "discovery_seconds", "dds"),
            "discovery_max_s": max(r["dds"]["discovery_seconds"] for r in dds),
            "held": max(r["dds"]["held_commands"] for r in dds),
            "inproc_tps": median_of(inproc, "ticks_per_second"),
            "load": statistics.median(r["load_before"] for r in dds),
            "repeats": len(dds),
        })
    return rows


def measure_hosts(swarm, scenario, ks, repeats, episodes):
    """One row per K: the scenario over DDS with K robots per agent process, `repeats` runs."""
    path = os.path.join(REPO, "configs", "scenarios", scenario + ".yaml")
    if not os.path.exists(path):
        sys.exit(f"{path} missing")
    rows = []
    for k in ks:
        runs = []
        for rep in range(repeats):
            m = swarm_run(swarm, path, episodes, "dds", timeout=600, robots_per_process=k)
            if m:
                runs.append(m)
                print(f"{scenario} K={k} rep {rep}: {m['ticks_per_second']:.0f} ticks/s, "
                      f"discovery {m['dds']['discovery_seconds']:.2f} s, "
                      f"{m['processes']} processes", flush=True)
        if not runs:
            continue
        rows.append({
            "k": k,
            "processes": runs[0]["processes"],
            "ticks": median_of(runs, "ticks"),
            "dds_tps": median_of(runs, "ticks_per_second"),
            "p50_us": median_of(runs, "tick_latency_p50_us", "dds"),
            "p99_us": median_of(runs, "tick_latency_p99_us", "dds"),
            "discovery_s": median_of(runs, "discovery_seconds", "dds"),
            "held": max(r["dds"]["held_commands"] for r in runs),
            "repeats": len(runs),
        })
    return rows


def hosts_markdown(rows, scenario):
    lines = [
        "| robots per process K | processes (world + agents) | ticks | ticks/s | tick p50 us "
        "| tick p99 us | discovery s | held cmds | runs |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['k']} | {r['processes']} | {r['ticks']:.0f} | {r['dds_tps']:.0f} | "
            f"{r['p50_us']:.0f} | {r['p99_us']:.0f} | {r['discovery_s']:.2f} | {r['held']} | "
            f"{r['repeats']} |")
    return "\n".join([f"{scenario}, `--policy consensus`, medians:", ""] + lines) + "\n"


def write_markdown(path, rows, floor, repeats):
    lines = [
        "# Swarm runtime benchmarks (issue 3)",
        "",
        f"Measured by `bench/swarm/scaling.py` on {time.strftime('%Y-%m-%d %H:%M')} "
        f"({os.cpu_count()} cores), {repeats} repeat(s) per row, medians shown. Loopback DDS "
        "(Cyclone 0.10.2, unicast discovery, one claimed domain per run), lockstep mode, "
        "`--policy consensus`. One process per agent plus the world and the orchestrator.",
        "",
        "Tick latency: from the world writing world_state(k) to the last command(k) taken "
        "(two DDS hops plus the neighbour exchange). Discovery: from the orchestrator starting "
        "the launch to the world passing its readiness barrier (every reader and writer "
        "matched, every agent announced). In-process: the same logic in one process, no DDS.",
        "",
    ]
    if floor:
        lines += [
            f"`ddsperf` ping/pong floor in the same session: round trip p50 "
            f"{floor['p50_us']:.1f} us, p99 {floor['p99_us']:.1f} us (12-byte samples).",
            "",
        ]
    lines += [
        "| scenario | agents | ticks | DDS ticks/s (best) | p50 us | p99 us | discovery s (max) "
        "| held cmds | inproc ticks/s | load avg |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['label']} | {r['agents']} | {r['ticks']:.0f} | {r['dds_tps']:.0f} "
            f"({r['dds_tps_max']:.0f}) | {r['p50_us']:.0f} | {r['p99_us']:.0f} | "
            f"{r['discovery_s']:.2f} ({r['discovery_max_s']:.2f}) | {r['held']} | "
            f"{r['inproc_tps']:.0f} | {r['load']:.1f} |")
    lines += [
        "",
        "`load avg` is the 1-minute load average just before the DDS runs. It includes the "
        "benchmark's own previous runs (a 64-agent run alone lifts it to about 10); other jobs "
        "shared the two cores when it is high at the small sizes.",
        "",
        "![scaling](benchmarks_swarm.png)",
        "",
    ]
    with open(path, "w") as f:
        f.write("\n".join(lines))


def plot(path, rows, floor):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot", file=sys.stderr)
        return
    by_agents = {}
    for r in rows:  # the three 4-agent scenarios: keep the median one
        by_agents.setdefault(r["agents"], []).append(r)
    xs = sorted(by_agents)
    pick = {a: sorted(by_agents[a], key=lambda r: r["dds_tps"])[len(by_agents[a]) // 2]
            for a in xs}
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    ax[0].plot(xs, [pick[a]["dds_tps"] for a in xs], "o-", label="DDS (processes)")
    ax[0].plot(xs, [pick[a]["inproc_tps"] for a in xs], "s--", label="in-process")
    ax[0].axhline(500, color="grey", lw=0.8, ls=":", label="500 ticks/s target")
    ax[0].set_yscale("log")
    ax[0].set_ylabel("ticks / s")
    ax[0].set_title("throughput")
    ax[1].plot(xs, [pick[a]["p50_us"] for a in xs], "o-", label="tick p50")
    ax[1].plot(xs, [pick[a]["p99_us"] for a in xs], "^-", label="tick p99")
    if floor:
        ax[1].axhline(floor["p50_us"], color="grey", ls=":", label="ddsperf RTT p50")
    ax[1].set_yscale("log")
    ax[1].set_ylabel("us")
    ax[1].set_title("tick latency (DDS)")
    ax[2].plot(xs, [pick[a]["discovery_s"] for a in xs], "o-")
    ax[2].set_ylabel("s")
    ax[2].set_title("discovery (launch -> all matched)")
    for a in ax:
        a.set_xlabel("agent processes")
        a.set_xticks(xs)
        a.grid(alpha=0.3)
    ax[0].legend()
    ax[1].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(REPO, "build"), help="build dir with bin/")
    ap.add_argument("--docs", default=os.path.join(REPO, "docs"), help="output folder")
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--json", help="also dump the raw rows here")
    ap.add_argument("--robots-per-process",
                    help="comma-separated K values: measure --scenario once per K instead")
    ap.add_argument("--scenario", default="scale_64", help="with --robots-per-process")
    ap.add_argument("--episodes", type=int, default=2, help="with --robots-per-process")
    args = ap.parse_args()
    swarm = os.path.join(args.build, "bin", "swarm")
    if not os.access(swarm, os.X_OK):
        sys.exit(f"{swarm} not found: build the `swarm` target first")
    if args.robots_per_process:
        try:
            ks = [int(k) for k in args.robots_per_process.split(",")]
        except ValueError:
            ap.error("--robots-per-process: comma-separated integers expected")
        if any(k < 1 for k in ks):
            ap.error("--robots-per-process: every K must be >= 1")
        rows = measure_hosts(swarm, args.scenario, ks, args.repeats, args.episodes)
        if args.json:
            with open(args.json, "w") as f:
                json.dump({"scenario": args.scenario, "rows": rows}, f, indent=2)
        print(hosts_markdown(rows, args.scenario))
        return
    os.makedirs(args.docs, exist_ok=True)
    floor = ddsperf_floor()
    print(f"ddsperf floor: {floor}", flush=True)
    rows = measure(swarm, args.repeats)
    floor_after = ddsperf_floor()
    if floor and floor_after:  # the floor drifts with the machine's load: report both ends
        floor = {k: (floor[k] + floor_after[k]) / 2 for k in floor}
    write_markdown(os.path.join(args.docs, "benchmarks_swarm.md"), rows, floor, args.repeats)
    plot(os.path.join(args.docs, "benchmarks_swarm.png"), rows, floor)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"floor": floor, "rows": rows}, f, indent=2)
    print(open(os.path.join(args.docs, "benchmarks_swarm.md")).read())


if __name__ == "__main__":
    main()
