#!/usr/bin/python3
"""Fault benchmark (issue 8): what a DDS run costs and keeps when its processes fail.

On formation_opposite with the scripted policy, in one session on this machine:
  - undisturbed: wall time of a run of --episodes episodes (the baseline);
  - hung agent: agent 1 gets SIGSTOP once the world ticks and is never continued;
  - killed world: the world gets SIGKILL after a quarter of the episodes;
  - SIGINT: the orchestrator gets SIGINT after a quarter of the episodes;
  - soak: the world's resident set, the restarts and the counters after 200, 1000, ... and
    --long-episodes episodes;
  - loss: every process drops 1 % and 5 % of its outgoing packets (Cyclone's XmitLossiness),
    --loss-episodes episodes, against the same episodes in process (byte equality, ticks/s).
Each disturbed run is compared with the undisturbed one: exit code, wall-time ratio, episodes
on disk (each exactly once), byte equality of episodes.csv, and the counters of metrics.json.

Every process is started by this script and stopped by its pid; every run has a timeout.

  /usr/bin/python3 bench/swarm/faults.py --build build [--episodes 200] [--long-episodes 2000]
      [--out docs/benchmarks_faults.md]
"""

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = os.path.join(REPO, "configs/scenarios/formation_opposite.yaml")


def children(pid, word):
    """Pids of the direct children of `pid` whose command line contains `word`."""
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                cmd = f.read().replace(b"\0", b" ").decode()
        except (OSError, ValueError, IndexError):
            continue
        if ppid == pid and word in cmd:
            out.append(int(entry))
    return out


def episodes_on_disk(out):
    try:
        with open(os.path.join(out, "episodes.csv")) as f:
            return [int(line.split(",", 1)[0]) for line in f.read().splitlines()[1:] if line]
    except OSError:
        return []


def rss_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def wait_until(predicate, timeout_s, what):
    deadline = time.monotonic() + timeout_s
    while not predicate():
        if time.monotonic() > deadline:
            raise RuntimeError(f"timed out waiting for {what}")
        time.sleep(0.02)


def run(build, out, episodes, disturb=None, timeout_s=1800, scenario=SCENARIO, extra=()):
    """Runs `swarm run` into `out`; disturb(proc, out) acts on it while it runs."""
    cmd = [os.path.join(build, "bin/swarm"), "run", scenario, "--out", out, "--policy",
           "scripted", "--episodes", str(episodes), "--progress", "off", *extra]
    start = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    found = {}
    try:
        if disturb:
            found = disturb(proc, out) or {}
        output, _ = proc.communicate(timeout=timeout_s)
    except BaseException:
        proc.kill()
        proc.wait()
        raise
    wall = time.monotonic() - start
    metrics = {}
    path = os.path.join(out, "metrics.json")
    if os.path.exists(path):
        with open(path) as f:
            metrics = json.load(f)
    return {"exit": proc.returncode, "wall": wall, "metrics": metrics, "output": output,
            "episodes": episodes_on_disk(out), **found}


def world_ticking(out):
    try:
        with open(os.path.join(out, "logs/world.log")) as f:
            return "matched and ready" in f.read()
    except OSError:
        return False


def hang_agent(proc, out):
    wait_until(lambda: world_ticking(out), 60, "the world to tick")
    victim = children(proc.pid, "--robot-id 1 ")[0]
    os.kill(victim, signal.SIGSTOP)
    return {"victim": victim}


def kill_world_after(n):
    def disturb(proc, out):
        wait_until(lambda: len(episodes_on_disk(out)) >= n, 300, f"{n} episodes")
        os.kill(children(proc.pid, "swarm-world")[0], signal.SIGKILL)
    return disturb


def sigint_after(n):
    def disturb(proc, out):
        wait_until(lambda: len(episodes_on_disk(out)) >= n, 300, f"{n} episodes")
        proc.send_signal(signal.SIGINT)
    return disturb


def world_stats(out):
    """The world's whole-run counters as of its last finished episode (logs/world_stats.json)."""
    try:
        with open(os.path.join(out, "logs/world_stats.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def soak_at(marks):
    """At each episode mark: the world's resident memory, the agent processes started so far
    (restarts = starts - robots) and the world's counters."""
    def disturb(proc, out):
        wait_until(lambda: world_ticking(out), 60, "the world to tick")
        world = children(proc.pid, "swarm-world")[0]
        agents = set(children(proc.pid, "swarm-agent"))
        robots = len(agents)
        seen = {}
        for mark in marks:
            wait_until(lambda: len(episodes_on_disk(out)) >= mark, 1800, f"{mark} episodes")
            agents |= set(children(proc.pid, "swarm-agent"))
            stats = world_stats(out)
            seen[mark] = {"rss_kib": rss_kib(world), "agent_restarts": len(agents) - robots,
                          "time_s": time.monotonic(),
                          **{k: stats.get(k, "-") for k in (
                              "held_commands", "missed_neighbour_states", "unresponsive_events",
                              "dropped_samples", "world_starts")}}
        return {"soak": seen}
    return disturb


def read(path):
    with open(path, "rb") as f:
        return f.read()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(REPO, "build"))
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--long-episodes", type=int, default=2000)
    ap.add_argument("--loss-episodes", type=int, default=10)
    ap.add_argument("--out", default=os.path.join(REPO, "docs/benchmarks_faults.md"))
    args = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="bnl-faults-")
    n = args.episodes
    rows = []

    def case(name, disturb=None, episodes=n):
        out = os.path.join(tmp, name)
        print(f"faults: {name} ({episodes} episodes) ...", file=sys.stderr, flush=True)
        r = run(args.build, out, episodes, disturb)
        r["dir"] = out
        return r

    base = case("undisturbed")
    hung = case("hung_agent", hang_agent)
    if "victim" in hung:  # killed and replaced by the run; make sure of it
        try:
            os.kill(hung["victim"], signal.SIGKILL)
        except ProcessLookupError:
            pass
    world = case("killed_world", kill_world_after(n // 4))
    sigint = case("sigint", sigint_after(n // 4))
    marks = sorted({m for m in (200, 1000, 2000, 5000, 10000) if m < args.long_episodes} |
                   {args.long_episodes})
    memory = case("memory", soak_at(marks), episodes=args.long_episodes)
    reference = os.path.join(tmp, "inproc")
    run(args.build, reference, args.loss_episodes, extra=("--transport", "inproc"))
    loss_rows = []
    for per_mille in (0, 10, 50):
        with open(SCENARIO) as f:
            text = f.read().replace("runtime:\n", f"runtime:\n  test_loss_per_mille: {per_mille}\n", 1)
        scenario = os.path.join(tmp, f"loss_{per_mille}.yaml")
        with open(scenario, "w") as f:
            f.write(text)
        print(f"faults: loss {per_mille / 10:g} % ({args.loss_episodes} episodes) ...",
              file=sys.stderr, flush=True)
        out = os.path.join(tmp, f"loss_{per_mille}")
        r = run(args.build, out, args.loss_episodes, scenario=scenario)
        m = r["metrics"]
        dds = m.get("dds", {})
        same = read(os.path.join(out, "trajectories.csv")) == read(
            os.path.join(reference, "trajectories.csv"))
        loss_rows.append(f"| {per_mille / 10:g} % | {r['exit']} | {r['wall']:.1f} s | "
                         f"{m.get('ticks_per_second', 0):.0f} | {len(r['episodes'])} | "
                         f"{'yes' if same else 'NO'} | {dds.get('held_commands', '-')} | "
                         f"{dds.get('missed_neighbour_states', '-')} | "
                         f"{dds.get('tick_latency_p50_us', 0) / 1000:.2f} / "
                         f"{dds.get('tick_latency_p99_us', 0) / 1000:.1f} ms |")

    base_eps = read(os.path.join(base["dir"], "episodes.csv"))
    for name, r in [("undisturbed", base), ("hung agent (SIGSTOP, never continued)", hung),
                    (f"world SIGKILL after {n // 4} episodes", world),
                    (f"SIGINT after {n // 4} episodes", sigint)]:
        m = r["metrics"]
        dds = m.get("dds", {})
        once = r["episodes"] == list(range(len(r["episodes"])))
        same = read(os.path.join(r["dir"], "episodes.csv")) == base_eps[:len(read(os.path.join(
            r["dir"], "episodes.csv")))]
        rows.append(f"| {name} | {r['exit']} | {r['wall']:.1f} s | {r['wall'] / base['wall']:.2f} | "
                    f"{len(r['episodes'])} | {'yes' if once else 'NO'} | {'yes' if same else 'NO'} | "
                    f"{m.get('world_restarts', '-')} | {m.get('agent_restarts', '-')} | "
                    f"{dds.get('hung_agents_killed', '-')} | {dds.get('unresponsive_events', '-')} | "
                    f"{dds.get('held_commands', '-')} | {m.get('interrupted', '-')} |")
    soak = memory["soak"]
    rss = {m: soak[m]["rss_kib"] for m in marks}
    mm = memory["metrics"]
    t0 = soak[marks[0]]["time_s"]
    soak_rows = [f"| {m} | {soak[m]['time_s'] - t0:.0f} s | {rss[m] / 1024:.1f} MiB | "
                 f"{rss[m] / rss[marks[0]]:.2f} | {soak[m]['agent_restarts']} | "
                 f"{soak[m]['world_starts']} | {soak[m]['held_commands']} | "
                 f"{soak[m]['missed_neighbour_states']} | {soak[m]['unresponsive_events']} | "
                 f"{soak[m]['dropped_samples']} |" for m in marks]
    text = "\n".join([
        "# Fault benchmark (`bench/swarm/faults.py`)",
        "",
        f"formation_opposite, scripted policy, {n} episodes over loopback DDS, one session. "
        "Wall ratio: against the undisturbed run. \"Same results\": episodes.csv equals the "
        "undisturbed run's (its first rows, for the interrupted run).",
        "",
        "| case | exit | wall | ratio | episodes | each once | same results | world restarts | "
        "agent restarts | hung killed | unresponsive | held commands | interrupted |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
        *rows,
        "",
        f"Soak, {args.long_episodes} episodes undisturbed (exit {memory['exit']}, "
        f"{memory['wall']:.0f} s, restarts {mm.get('restarts', '-')}). Over time, at each "
        "episode mark: the world's resident memory (and its ratio to the first mark), agent "
        "restarts, world starts and the world's whole-run counters:",
        "",
        "| episodes | time since first mark | world RSS | RSS ratio | agent restarts | "
        "world starts | held commands | missed neighbour states | unresponsive | "
        "dropped samples |",
        "|---|---|---|---|---|---|---|---|---|---|",
        *soak_rows,
        "",
        f"Packet loss (`runtime.test_loss_per_mille`, every process), {args.loss_episodes} "
        "episodes, against the same episodes in process:",
        "",
        "| loss | exit | wall | ticks/s | episodes | trajectories = inproc | held commands | "
        "missed neighbour states | tick latency p50 / p99 |",
        "|---|---|---|---|---|---|---|---|---|",
        *loss_rows,
        "",
        "Command: `/usr/bin/python3 bench/swarm/faults.py --build build --episodes "
        f"{n} --long-episodes {args.long_episodes} --loss-episodes {args.loss_episodes}`",
        "",
    ])
    with open(args.out, "w") as f:
        f.write(text)
    print(text)
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
