"""A fresh network namespace whose only interface is `lo`, for measuring what one run sends.

Inside it, `lo`'s counters carry only the packets of the processes started there, so the bytes
and packets a run puts on the wire are the counter deltas around it. Needs root (`ip netns`).
On loopback every packet is counted once as sent and once as received: tx == rx.
"""

import contextlib
import json
import os
import subprocess


class NamespaceError(RuntimeError):
    pass


def _ip(*args):
    r = subprocess.run(["ip", *args], capture_output=True, text=True, timeout=30)
    if r.returncode != 0:
        raise NamespaceError(f"ip {' '.join(args)}: {r.stderr.strip() or r.returncode}")
    return r.stdout


class LoopbackNamespace:
    def __init__(self, name):
        self.name = name

    def command(self, argv):
        """argv run inside the namespace (`ip netns exec` execs it: no extra process)."""
        return ["ip", "netns", "exec", self.name, *argv]

    def inode(self):
        """The namespace's inode: /proc/<pid>/ns/net of its processes reads net:[inode]."""
        return os.stat(f"/run/netns/{self.name}").st_ino

    def lo_counters(self):
        """{'tx_bytes', 'tx_packets', 'rx_bytes', 'rx_packets'} of the namespace's `lo`."""
        stats = json.loads(_ip("-n", self.name, "-j", "-s", "link", "show", "lo"))[0]["stats64"]
        return {f"{d}_{k}": stats[d][k] for d in ("tx", "rx") for k in ("bytes", "packets")}


@contextlib.contextmanager
def loopback_namespace(tag):
    """Creates bnl-scale-<pid>-<tag> with `lo` up, yields it, and always deletes it."""
    name = f"bnl-scale-{os.getpid()}-{tag}"
    _ip("netns", "add", name)
    try:
        _ip("-n", name, "link", "set", "lo", "up")
        yield LoopbackNamespace(name)
    finally:
        subprocess.run(["ip", "netns", "delete", name], capture_output=True, timeout=30)


def lo_delta(before, after):
    return {k: after[k] - before[k] for k in before}
