#!/usr/bin/python3
"""Issue 23: one 4-robot lockstep tick traced end to end (write, deliver, wake, compute, write).

Runs formation_opposite (--policy scripted, over DDS, K robots per agent process) with the given
build and, once it ticks, records every CPU's scheduler events and the run's sendmsg calls for
`--seconds` (`perf record -a`: sched_wakeup, sched_switch, sys_enter_sendmsg). Then prints:
  - per tick (a tick starts when the world's main thread sends after a pause of 50 us or more:
    the world_state burst): the wake-ups of the run's threads by thread name, and its sendmsg
    calls (packets) by thread name;
  - the events of the median-length tick, in microseconds from its first send.
Needs root (perf). Bounded: the run has a timeout and is stopped by its pid.

  /usr/bin/python3 bench/swarm/tick_trace.py --bin build/bin [--k 1] [--seconds 0.4]
"""

import argparse
import collections
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import yaml

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# perf script's default line: comm tid [cpu] seconds: event: fields
_LINE = re.compile(r"^\s*(.+?)\s+(\d+)\s+\[\d+\]\s+([0-9.]+):\s+([a-z_:]+):\s*(.*)$")
_WAKE_TARGET = re.compile(r"comm=(.+?) pid=(\d+)")


def tree_threads(root):
    """{tid: (process name, thread name)} of root and its descendants."""
    out, todo = {}, [root]
    while todo:
        pid = todo.pop()
        try:
            with open(f"/proc/{pid}/comm") as f:
                pname = f.read().strip()
            for tid in os.listdir(f"/proc/{pid}/task"):
                with open(f"/proc/{pid}/task/{tid}/comm") as f:
                    out[int(tid)] = (pname, f.read().strip())
                with open(f"/proc/{pid}/task/{tid}/children") as f:
                    todo.extend(int(c) for c in f.read().split())
        except OSError:
            continue
    return out


def record(bin_dir, k, seconds, work):
    with open(os.path.join(REPO, "configs/scenarios/formation_opposite.yaml")) as f:
        config = yaml.safe_load(f)
    if k > 1:
        config.setdefault("deployment", {})["robots_per_process"] = k
    path = os.path.join(work, "config.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(config, f, sort_keys=False)
    argv = [os.path.join(bin_dir, "swarm"), "run", path, "--out", os.path.join(work, "run"),
            "--transport", "dds", "--policy", "scripted", "--episodes", "400", "--progress", "off"]
    run = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        stats = os.path.join(work, "run", "logs", "episode_times.csv")
        deadline = time.monotonic() + 60
        while not os.path.exists(stats) and time.monotonic() < deadline:
            time.sleep(0.1)  # the first episode is done: discovery is over
        threads = tree_threads(run.pid)
        data = os.path.join(work, "perf.data")
        subprocess.run(["perf", "record", "-a", "-q", "-m", "16M", "-o", data,
                        "-e", "sched:sched_wakeup", "-e", "sched:sched_switch",
                        "-e", "syscalls:sys_enter_sendmsg", "--", "sleep", str(seconds)],
                       check=True, timeout=60, stdout=subprocess.DEVNULL)
        threads.update(tree_threads(run.pid))
    finally:
        run.terminate()  # by pid: the run this function started
        try:
            run.wait(timeout=30)
        except subprocess.TimeoutExpired:
            run.kill()
            run.wait()
    script = subprocess.run(["perf", "script", "-i", data], capture_output=True, text=True,
                            timeout=120, check=True).stdout
    return threads, script


def events(threads, script):
    """[(t_us, kind, who)] of the run's threads: kind 'send' (sendmsg by who) or 'wake' (who
    woken)."""
    out = []
    for line in script.splitlines():
        m = _LINE.match(line)
        if not m:
            continue
        tid, t, event, rest = int(m.group(2)), float(m.group(3)) * 1e6, m.group(4), m.group(5)
        if event.endswith("sendmsg") and tid in threads:
            out.append((t, "send", tid))
        elif event.endswith("sched_wakeup"):
            w = _WAKE_TARGET.search(rest)
            if w and int(w.group(2)) in threads:
                out.append((t, "wake", int(w.group(2))))
    return sorted(out)


def name(threads, tid):
    pname, tname = threads[tid]
    return f"{pname}/{tname}" if pname != tname else pname


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", required=True, help="folder of swarm, swarm-world, swarm-agent")
    ap.add_argument("--k", type=int, default=1, help="robots per agent process (1 or 4)")
    ap.add_argument("--seconds", type=float, default=0.4, help="how long to record")
    a = ap.parse_args()
    if shutil.which("perf") is None:
        sys.exit("tick_trace.py: needs perf (Debian linux-perf)")
    work = tempfile.mkdtemp(prefix="bnl-trace-")
    try:
        threads, script = record(os.path.abspath(a.bin), a.k, a.seconds, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    ev = events(threads, script)
    world_main = {tid for tid, (p, t) in threads.items() if p == t == "swarm-world"}
    starts, last = [], -1e18
    for t, kind, tid in ev:
        if kind == "send" and tid in world_main:
            if t - last >= 50:
                starts.append(t)
            last = t
    if len(starts) < 3:
        sys.exit(f"tick_trace.py: only {len(starts)} ticks recorded")
    ticks = list(zip(starts, starts[1:]))
    per_tick = collections.Counter()
    for t, kind, tid in ev:
        if starts[0] <= t < starts[-1]:
            per_tick[(kind, name(threads, tid))] += 1
    n = len(ticks)
    print(f"{n} ticks in {a.seconds} s (K = {a.k}); per tick:")
    for kind in ("wake", "send"):
        total = sum(c for (k, _), c in per_tick.items() if k == kind)
        print(f"  {'wake-ups' if kind == 'wake' else 'sendmsg'}: {total / n:.1f}")
        for (k, who), c in sorted(per_tick.items(), key=lambda x: -x[1]):
            if k == kind and c / n >= 0.05:
                print(f"    {who}: {c / n:.2f}")
    lengths = [b - e for e, b in ticks]
    median_len = statistics.median(lengths)
    print(f"tick length (world send to world send) p50 {median_len:.0f} us")
    begin, end = min(ticks, key=lambda se: abs((se[1] - se[0]) - median_len))
    print(f"events of a median tick ({end - begin:.0f} us), us from its first send:")
    for t, kind, tid in ev:
        if begin <= t < end:
            print(f"  {t - begin:8.1f}  {kind:4s}  {name(threads, tid)} ({tid})")


if __name__ == "__main__":
    main()
