#!/usr/bin/python3
"""Hang recovery benchmark (issue 21): the wall time one hung agent costs a DDS run.

formation_opposite, scripted policy, --episodes episodes over loopback DDS. Each round runs, for
every build given (old and new binaries interleaved in one session, so both meet the same
machine load):
  - undisturbed: the baseline wall time;
  - hung: agent 1 gets SIGSTOP once the world ticks and is never continued (the run must detect,
    kill and replace it).
Per build it reports the medians over --rounds rounds of the wall times, of the extra wall time
of the hung run (hung - undisturbed of the same round) and of the hang's phases, read from the
logs' timestamps (spdlog, ms): SIGSTOP -> the replacement process logged its start -> it was
ready (announced) -> the world saw robot 1 answer again; and where the time went: the world's
loop time per episode (logs/episode_times.csv) above the undisturbed run's, summed over the
episodes around the hang, and the time after the last episode until the run exited.

--mode deadlock hangs agent 1 another way: it is frozen by the cgroup v1 freezer
(/sys/fs/cgroup/freezer; root), so that every thread stops but the process is not stopped by a
signal (its state is D, not T): the fast SIGSTOP rule does not see it, as it would not see a
deadlock; only the no-progress rule (or the held backstop) does. The script thaws it when the
run's SIGKILL is pending, so it dies at once as a deadlocked process would (a frozen v1 task
keeps a SIGKILL pending until it is thawed). An unmodified build meets the same fault, so old and
new builds compare.

Every process is started by this script and stopped by its pid; every run has a timeout.

  /usr/bin/python3 bench/swarm/hang_recovery.py --build OLD_BUILD --build NEW_BUILD \
      [--mode stop|deadlock] [--episodes 200] [--rounds 5] [--out docs/benchmarks_faults.md]
"""

import argparse
import datetime
import json
import os
import shlex
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time

from faults import children  # the same folder: pids of a process's children by command

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = os.path.join(REPO, "configs/scenarios/formation_opposite.yaml")
SECTIONS = {
    "stop": "## Hang recovery (`bench/swarm/hang_recovery.py`)",
    "deadlock": "## Hang recovery, deadlocked agent "
                "(`bench/swarm/hang_recovery.py --mode deadlock`)",
}
FAULTS = {
    "stop": "gets SIGSTOP once the world ticks and is never continued",
    "deadlock": "is frozen by the cgroup freezer once the world ticks (every thread stops, "
                "state D: a deadlock as /proc shows it) and thawed only when the run's SIGKILL "
                "is pending",
}
FREEZER = "/sys/fs/cgroup/freezer"
SIGKILL_BIT = 1 << (signal.SIGKILL - 1)


class Freezer:
    """A v1 freezer cgroup of its own holding one process; thaws it once a SIGKILL is pending."""

    def __init__(self, pid):
        self.pid = pid
        self.path = os.path.join(FREEZER, f"bnl-hang-{os.getpid()}-{pid}")
        os.mkdir(self.path)
        self._write("cgroup.procs", str(pid))
        self._write("freezer.state", "FROZEN")
        self.done = threading.Event()
        self.thread = threading.Thread(target=self._thaw_at_kill, daemon=True)
        self.thread.start()

    def _write(self, name, text):
        with open(os.path.join(self.path, name), "w") as f:
            f.write(text)

    def _kill_pending(self):
        for line in read_text(f"/proc/{self.pid}/status").splitlines():
            if line.startswith(("SigPnd:", "ShdPnd:")) and int(line.split()[1], 16) & SIGKILL_BIT:
                return True
        return False

    def _thaw_at_kill(self):
        while not self.done.is_set():
            if self._kill_pending() or not os.path.exists(f"/proc/{self.pid}"):
                break
            time.sleep(0.002)
        self._write("freezer.state", "THAWED")

    def close(self):
        self.done.set()
        self.thread.join()
        for _ in range(500):  # the cgroup can go once its process has
            try:
                os.rmdir(self.path)
                return
            except OSError:
                time.sleep(0.01)


def read_text(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError:
        return ""


def log_times(path, text):
    """Unix times of the log lines of `path` that contain `text` (spdlog's default pattern)."""
    out = []
    for line in read_text(path).splitlines():
        if text in line and line.startswith("["):
            stamp = line[1:24]
            out.append(datetime.datetime.strptime(stamp, "%Y-%m-%d %H:%M:%S.%f").timestamp())
    return out


def episode_times(out):
    """Loop time of each episode [s] from logs/episode_times.csv (cumulative wall_seconds)."""
    rows = read_text(os.path.join(out, "logs/episode_times.csv")).splitlines()[1:]
    cumulative = [float(r.split(",")[1]) for r in rows if r]
    return [b - a for a, b in zip([0.0] + cumulative, cumulative)]


def run(build, out, episodes, hang, mode="stop", timeout_s=600):
    cmd = [os.path.join(build, "bin/swarm"), "run", SCENARIO, "--out", out, "--policy",
           "scripted", "--episodes", str(episodes), "--progress", "off"]
    start = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    victim = None
    stopped_at = None
    freezer = None
    try:
        if hang:
            deadline = time.monotonic() + 60
            while "matched and ready" not in read_text(os.path.join(out, "logs/world.log")):
                if time.monotonic() > deadline:
                    raise RuntimeError("the world never ticked")
                time.sleep(0.01)
            victim = children(proc.pid, "--robot-id 1 ")[0]
            stopped_at = time.time()
            if mode == "stop":
                os.kill(victim, signal.SIGSTOP)
            else:
                freezer = Freezer(victim)
        output, _ = proc.communicate(timeout=timeout_s)
    except BaseException:
        proc.kill()
        proc.wait()
        raise
    finally:
        if freezer is not None:
            freezer.close()
        if victim is not None:
            try:
                os.kill(victim, signal.SIGKILL)  # if the run did not
            except ProcessLookupError:
                pass
    wall = time.monotonic() - start
    if proc.returncode != 0:
        raise RuntimeError(f"{cmd} exited {proc.returncode}:\n{output}")
    r = {"wall": wall, "episode_s": episode_times(out), "output": output}
    with open(os.path.join(out, "metrics.json")) as f:
        dds = json.load(f)["dds"]
    r["longest_tick_s"] = dds["tick_latency_max_us"] * 1e-6
    r["held"] = dds["held_commands"]
    world_log = os.path.join(out, "logs/world.log")
    last = log_times(world_log, "ticks this start")
    ended = time.time()
    r["tail_s"] = ended - last[-1] if last else float("nan")
    if hang:
        agent_log = os.path.join(out, "logs/agent_1.log")
        starts = [t for t in log_times(agent_log, "domain") if t > stopped_at]
        ready = [t for t in log_times(agent_log, "agent 1: ready") if t > stopped_at]
        silent = [t for t in log_times(world_log, "robot 1 is not answering") if t > stopped_at]
        back = [t for t in log_times(world_log, "robot 1 answers again") if t > stopped_at]
        nan = float("nan")
        r["restarted_s"] = starts[0] - stopped_at if starts else nan
        r["ready_s"] = ready[0] - stopped_at if ready else nan
        r["held_s"] = silent[0] - stopped_at if silent else nan
        r["back_s"] = back[0] - stopped_at if back else nan
        r["stopped_at"] = stopped_at
    return r


def replace_section(doc, heading, text):
    """`doc` with the section under `heading` (up to the next "## " heading) replaced by `text`,
    or with `text` appended when it has no such section."""
    if heading not in doc:
        return doc.rstrip("\n") + "\n\n" + text if doc.strip() else text
    before, rest = doc.split(heading, 1)
    following = rest.find("\n## ")
    after = rest[following + 1:] if following >= 0 else ""
    return before + text.rstrip("\n") + "\n" + ("\n" + after if after else "")


def median(values):
    values = [v for v in values if v == v]
    return statistics.median(values) if values else float("nan")


def fmt(seconds):
    return "-" if seconds != seconds else f"{seconds:.2f} s"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", action="append", required=True,
                    help="a build folder (bin/swarm); give it once per build to compare")
    ap.add_argument("--label", action="append", help="a name per --build (default: its path)")
    ap.add_argument("--mode", choices=sorted(SECTIONS), default="stop",
                    help="how agent 1 hangs: SIGSTOP, or frozen as a deadlock (root, cgroup v1)")
    ap.add_argument("--episodes", type=int, default=200)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(REPO, "docs/benchmarks_faults.md"))
    args = ap.parse_args()
    labels = args.label or args.build
    tmp = tempfile.mkdtemp(prefix="bnl-hang-")
    results = {label: [] for label in labels}
    for k in range(args.rounds):
        for build, label in zip(args.build, labels):
            print(f"hang: round {k + 1}/{args.rounds}, {label} ...", file=sys.stderr, flush=True)
            base_dir = os.path.join(tmp, f"{k}_{len(results[label])}_base")
            hung_dir = os.path.join(tmp, f"{k}_{len(results[label])}_hung")
            base = run(build, base_dir, args.episodes, hang=False)
            hung = run(build, hung_dir, args.episodes, hang=True, mode=args.mode)
            # Where the time went: the episodes' loop time above the undisturbed run's.
            slow = [h - b for h, b in zip(hung["episode_s"], base["episode_s"])]
            hung["slow_episodes_s"] = sum(s for s in slow if s > 0.05)
            hung["extra_s"] = hung["wall"] - base["wall"]
            hung["extra_tail_s"] = hung["tail_s"] - base["tail_s"]
            results[label].append({"base": base, "hung": hung})
            shutil.rmtree(base_dir, ignore_errors=True)
            shutil.rmtree(hung_dir, ignore_errors=True)
    rows = []
    for label in labels:
        rs = results[label]
        h = [r["hung"] for r in rs]
        rows.append(
            f"| {label} | {fmt(median([r['base']['wall'] for r in rs]))} | "
            f"{fmt(median([x['wall'] for x in h]))} | {fmt(median([x['extra_s'] for x in h]))} | "
            f"{fmt(median([x['held_s'] for x in h]))} | "
            f"{fmt(median([x['restarted_s'] for x in h]))} | "
            f"{fmt(median([x['ready_s'] for x in h]))} | {fmt(median([x['back_s'] for x in h]))} | "
            f"{fmt(median([x['slow_episodes_s'] for x in h]))} | "
            f"{fmt(median([x['extra_tail_s'] for x in h]))} | "
            f"{fmt(median([x['longest_tick_s'] for x in h]))} | "
            f"{median([x['held'] for x in h]):.0f} |")
        each = ", ".join(f"{x['extra_s']:.2f}" for x in h)
        rows.append(f"|  | (extra per round: {each}) | | | | | | | | | | |")
    text = "\n".join([
        SECTIONS[args.mode],
        "",
        f"formation_opposite, scripted policy, {args.episodes} episodes over loopback DDS; agent 1 "
        f"{FAULTS[args.mode]}. Medians of "
        f"{args.rounds} rounds; each round runs every build's undisturbed and hung run, builds "
        "interleaved in one session. Extra: hung wall - undisturbed wall of the same round. "
        "Times after the hang began, from the logs: the world flags robot 1 not answering (if it "
        "does), the replacement process starts, announces itself (ready), and the world sees "
        "robot 1 answer again. Slow episodes: the hung run's per-episode loop time above the "
        "undisturbed run's, summed where it exceeds 50 ms. Tail: from the world's last line to "
        "the run's exit, hung minus undisturbed. Longest tick: the hung run's longest wait for a "
        "tick's commands (the stall of the hang; metrics.json tick_latency_max_us); held commands: "
        "the hung run's." + (" (The hung-agent row of the first table above "
                             "predates issue 21: `faults.py` was not rerun, its soak takes "
                             "minutes.)" if args.mode == "stop" else ""),
        "",
        "| build | undisturbed | hung | extra | not answering | restarted | ready | answers "
        "again | slow episodes | tail | longest tick | held commands |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
        *rows,
        "",
        "Command: `/usr/bin/python3 bench/swarm/hang_recovery.py " +
        " ".join(f"--build {shlex.quote(b)} --label {shlex.quote(l)}"
                 for b, l in zip(args.build, labels)) +
        f" --mode {args.mode} --episodes {args.episodes} --rounds {args.rounds}`",
        "",
    ])
    print(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(replace_section(read_text(args.out), SECTIONS[args.mode], text))
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
