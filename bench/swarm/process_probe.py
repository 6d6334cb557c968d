"""Runs one command and measures its whole process tree: CPU time, resident memory, and (in a
private network namespace) the loopback traffic over time.

- CPU: resource.getrusage(RUSAGE_CHILDREN) deltas around the child. They hold every process of
  the tree that was waited for: the child, and its descendants that it (or they) waited for.
- Samples every `period_s` (a thread of this process; its own CPU is RUSAGE_SELF, not counted):
  the tree (from /proc/<pid>/task/<tid>/children), the sum of VmRSS over it [KiB], its CPU so
  far (utime + stime + cutime + cstime of the live processes, /proc/<pid>/stat, clock ticks), the
  live threads' CPU (schedstat, ns) and, given the namespace's inode, `lo`'s counters there
  (/proc/<pid>/net/dev of the child).
The sampled CPU at the last sample is a cross-check of the rusage figure (the agents and the
world must be in it), and the samples give the CPU and traffic of a time window (the tick loop).
"""

import bisect
import os
import resource
import signal
import subprocess
import threading
import time

CLOCK_TICK_S = 1.0 / os.sysconf("SC_CLK_TCK")


def _read(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError:  # the process ended between listing and reading
        return None


def process_tree(root):
    """root and all its live descendants, parents first."""
    order, todo = [], [root]
    while todo:
        pid = todo.pop()
        order.append(pid)
        try:
            tids = os.listdir(f"/proc/{pid}/task")
        except OSError:
            continue
        for tid in tids:
            text = _read(f"/proc/{pid}/task/{tid}/children")
            if text:
                todo.extend(int(c) for c in text.split())
    return order


def _rss_kib(pid):
    text = _read(f"/proc/{pid}/status")
    for line in (text or "").splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return 0


def _cpu_s(pid):
    """utime + stime + cutime + cstime [s] (fields 14-17 of /proc/<pid>/stat)."""
    text = _read(f"/proc/{pid}/stat")
    if not text:
        return 0.0
    fields = text[text.rindex(")") + 2:].split()  # fields from 3 (state) on
    return sum(int(v) for v in fields[11:15]) * CLOCK_TICK_S


def _own_cpu_s(pid):
    """utime + stime [s] of pid alone, without its children."""
    text = _read(f"/proc/{pid}/stat")
    if not text:
        return 0.0
    return sum(int(v) for v in text[text.rindex(")") + 2:].split()[11:13]) * CLOCK_TICK_S


def _thread_cpu_s(pid):
    """CPU time of pid's live threads [s], nanosecond resolution (/proc/<pid>/task/*/schedstat,
    first field). Threads and children that ended are not in it: for time windows in which the
    tree's processes are alive."""
    try:
        tids = os.listdir(f"/proc/{pid}/task")
    except OSError:
        return 0.0
    total = 0
    for tid in tids:
        text = _read(f"/proc/{pid}/task/{tid}/schedstat")
        if text:
            total += int(text.split()[0])
    return total * 1e-9


def _lo_counters(pid, net_inode):
    """(tx_bytes, tx_packets) of `lo` in pid's network namespace if that is net_inode (the child
    is not yet in it before `ip netns exec` switched), else None."""
    try:
        if os.readlink(f"/proc/{pid}/ns/net") != f"net:[{net_inode}]":
            return None
    except OSError:
        return None
    for line in (_read(f"/proc/{pid}/net/dev") or "").splitlines():
        name, _, rest = line.partition(":")
        if name.strip() == "lo":
            v = [int(x) for x in rest.split()]
            return v[8], v[9]
    return None


class TreeSampler(threading.Thread):
    def __init__(self, root, period_s, t0, net_inode):
        super().__init__(daemon=True)
        self.root, self.period_s, self.t0, self.net_inode = root, period_s, t0, net_inode
        # (t since t0 [s], rss_kib, cpu_s, lo_tx_bytes, lo_tx_packets, live_cpu_s, root_cpu_s):
        # cpu_s counts the reaped children (cutime), live_cpu_s is precise but only the live.
        self.samples = []
        self.last_tree = [root]
        self.max_processes = 0
        self._done = threading.Event()

    def run(self):
        while not self._done.is_set():
            tree = process_tree(self.root)
            t = time.monotonic() - self.t0
            lo = _lo_counters(self.root, self.net_inode) if self.net_inode else None
            lo = lo or (None, None)
            if len(tree) > 1 or os.path.exists(f"/proc/{self.root}/stat"):
                self.last_tree = tree
                self.max_processes = max(self.max_processes, len(tree))
                self.samples.append((t, sum(_rss_kib(p) for p in tree),
                                     sum(_cpu_s(p) for p in tree), *lo,
                                     sum(_thread_cpu_s(p) for p in tree), _own_cpu_s(self.root)))
            self._done.wait(self.period_s)

    def stop(self):
        self._done.set()
        self.join()


def value_at(samples, column, t):
    """Column `column` of the samples, linearly interpolated at time t (clamped to the ends), from
    the samples that have it; None if none has."""
    samples = [s for s in samples if s[column] is not None]
    if not samples:
        return None
    times = [s[0] for s in samples]
    i = bisect.bisect_left(times, t)
    if i <= 0:
        return samples[0][column]
    if i >= len(samples):
        return samples[-1][column]
    (t0, v0), (t1, v1) = (times[i - 1], samples[i - 1][column]), (times[i], samples[i][column])
    return v0 + (v1 - v0) * (t - t0) / (t1 - t0) if t1 > t0 else v1


def _stop_tree(proc, sampler, grace_s):
    """SIGTERM to the child (the orchestrator stops its own children), then SIGKILL to every
    process of the tree still there: the live tree, or if the child is gone the last sampled
    one, of which only processes still named swarm* (a pid is not reused by an unrelated one)."""
    proc.send_signal(signal.SIGTERM)
    try:
        proc.wait(timeout=grace_s)
    except subprocess.TimeoutExpired:
        pass
    alive = proc.poll() is None
    for pid in reversed(process_tree(proc.pid) if alive else sampler.last_tree):
        if not alive and not (_read(f"/proc/{pid}/comm") or "").startswith("swarm"):
            continue
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    proc.wait()


def run_measured(argv, timeout_s, period_s=0.15, log_path=None, net_inode=None):
    """Runs argv to the end (or stops it after timeout_s). Returns a dict: returncode,
    timed_out, wall_s, cpu_s (rusage), sampled_cpu_s (last sample), peak_rss_kib,
    root_cpu_s (the child alone, last sample), max_processes, samples (times since the launch)."""
    log = open(log_path, "w") if log_path else subprocess.DEVNULL
    try:
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.monotonic()
        proc = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT)
        sampler = TreeSampler(proc.pid, period_s, t0, net_inode)
        sampler.start()
        timed_out = False
        try:
            proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            timed_out = True
            _stop_tree(proc, sampler, grace_s=15)
        wall = time.monotonic() - t0
        sampler.stop()
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    finally:
        if log_path:
            log.close()
    samples = sampler.samples
    return {
        "returncode": proc.returncode,
        "timed_out": timed_out,
        "wall_s": wall,
        "cpu_s": (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime),
        "sampled_cpu_s": samples[-1][2] if samples else None,
        "root_cpu_s": samples[-1][6] if samples else None,
        "peak_rss_kib": max((s[1] for s in samples), default=None),
        "max_processes": sampler.max_processes,
        "samples": samples,
    }
