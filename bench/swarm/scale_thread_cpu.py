#!/usr/bin/python3
"""Where a DDS tick's CPU goes, by process and thread (issue 23): one `swarm run` of a scenario
over DDS per build, and the CPU time of every thread of its process tree (utime + stime from
/proc/<pid>/task/<tid>/stat) over a window of the tick loop, per tick. The window starts once
the world's log says every agent is ready (plus --settle seconds) and lasts --window seconds;
the ticks in it are the ticks/s of metrics.json times the window. Threads are grouped by process
(world, agents, orchestrator) and Cyclone thread name (the main loop, recvUC = the unicast
receive thread, tev = timed events, dq.* = delivery queues).

  /usr/bin/python3 bench/swarm/scale_thread_cpu.py --bin /tmp/base/bin --bin build/bin \\
      [--config configs/scenarios/scale_1024.yaml] [--episodes 30] [--window 4]

Runs each build in turn (the order given), at the caller's nice; bounded by --timeout.
"""

import argparse
import json
import os
import shutil
import subprocess
import tempfile
import time
from collections import defaultdict

TICKS_PER_SECOND = os.sysconf("SC_CLK_TCK")


def descendants(root):
    """Pids of `root` and every process below it."""
    children = defaultdict(list)
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            children[int(fields[1])].append(int(entry))
        except OSError:
            continue
    out, todo = [], [root]
    while todo:
        pid = todo.pop()
        out.append(pid)
        todo.extend(children.get(pid, []))
    return out


def thread_cpu(pids):
    """{(process name, thread name): CPU seconds} over every thread of `pids`."""
    cpu = defaultdict(float)
    for pid in pids:
        try:
            with open(f"/proc/{pid}/comm") as f:
                process = f.read().strip()
            tids = os.listdir(f"/proc/{pid}/task")
        except OSError:
            continue
        for tid in tids:
            try:
                with open(f"/proc/{pid}/task/{tid}/stat") as f:
                    text = f.read()
            except OSError:
                continue
            name = text[text.index("(") + 1:text.rindex(")")]
            fields = text.rsplit(")", 1)[1].split()
            thread = "main" if tid == str(pid) else name
            cpu[(process, thread)] += (int(fields[11]) + int(fields[12])) / TICKS_PER_SECOND
    return cpu


def measure(bin_dir, config, episodes, settle_s, window_s, timeout_s):
    out = tempfile.mkdtemp(prefix="bnl-thread-cpu-")
    run = os.path.join(out, "run")
    argv = [os.path.join(bin_dir, "swarm"), "run", config, "--out", run, "--transport", "dds",
            "--policy", "consensus", "--episodes", str(episodes), "--progress", "off"]
    p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.time() + timeout_s
        world_log = os.path.join(run, "logs", "world.log")
        while time.time() < deadline:
            if os.path.exists(world_log) and "matched and ready" in open(world_log).read():
                break
            time.sleep(0.2)
        time.sleep(settle_s)
        before = thread_cpu(descendants(p.pid))
        time.sleep(window_s)
        after = thread_cpu(descendants(p.pid))
        p.wait(timeout=max(1.0, deadline - time.time()))
        with open(os.path.join(run, "metrics.json")) as f:
            metrics = json.load(f)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
        shutil.rmtree(out, ignore_errors=True)
    ticks = metrics["ticks_per_second"] * window_s
    groups = defaultdict(float)
    for key, seconds in after.items():
        process, thread = key
        role = "agents" if process == "swarm-agent" else (
            "world" if process == "swarm-world" else "orchestrator")
        kind = thread if thread in ("main", "recvUC", "tev") else "other"
        groups[f"{role} {kind}"] += seconds - before.get(key, 0.0)
    return {"ticks_per_second": metrics["ticks_per_second"],
            "ms_per_tick": {k: 1e3 * v / ticks for k, v in sorted(groups.items())}}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", action="append", required=True,
                    help="folder of a build's binaries (repeat for each build)")
    ap.add_argument("--config", default="configs/scenarios/scale_1024.yaml")
    ap.add_argument("--episodes", type=int, default=30)
    ap.add_argument("--settle", type=float, default=1.0, help="seconds after readiness")
    ap.add_argument("--window", type=float, default=4.0, help="seconds measured")
    ap.add_argument("--timeout", type=float, default=300.0)
    a = ap.parse_args()
    print(f"load {os.getloadavg()[0]:.1f}")
    for bin_dir in a.bin:
        r = measure(bin_dir, a.config, a.episodes, a.settle, a.window, a.timeout)
        total = sum(r["ms_per_tick"].values())
        print(f"{bin_dir}: {r['ticks_per_second']:.1f} ticks/s, CPU {total:.2f} ms per tick: " +
              ", ".join(f"{k} {v:.2f}" for k, v in r["ms_per_tick"].items()))
    print(f"load {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
