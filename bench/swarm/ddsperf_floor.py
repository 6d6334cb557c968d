"""The floor of one DDS request/response on this machine: `ddsperf ping`/`pong` (Debian
cyclonedds-tools) between two processes in a fresh loopback-only network namespace, with the
project's loopback rules (DDS.md: one interface, 127.0.0.1; no multicast; unicast peer).
"""

import re
import shutil
import statistics
import subprocess

from net_namespace import loopback_namespace

LOOPBACK_XML = (
    '<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface address="127.0.0.1"/>'
    "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>10"
    '</MaxAutoParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery>'
    "</Domain></CycloneDDS>"
)

# ddsperf ping prints one line per second: "... 50% 14.2us 90% ... 99% 25.1us ...".
_QUANTILES = re.compile(r"\b50% ([0-9.]+)us .*\b99% ([0-9.]+)us")


def measure_floor(seconds, tag):
    """{'rtt_p50_us', 'rtt_p99_us', 'lines'}: medians over ddsperf's per-second reports of the
    12-byte ping/pong round trip, or None without ddsperf or output."""
    if shutil.which("ddsperf") is None:
        return None
    env = {"CYCLONEDDS_URI": LOOPBACK_XML, "PATH": "/usr/bin:/bin"}
    with loopback_namespace(tag) as ns:
        pong = subprocess.Popen(ns.command(["ddsperf", "-D", str(seconds + 3), "pong", "waitset"]),
                                env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            ping = subprocess.run(ns.command(["ddsperf", "-D", str(seconds), "ping", "waitset"]),
                                  env=env, capture_output=True, text=True, timeout=seconds + 30)
        except subprocess.TimeoutExpired:  # run() has killed the ping it started
            return None
        finally:
            pong.kill()  # by pid: the pong this function started
            pong.wait()
    found = [m.groups() for m in _QUANTILES.finditer(ping.stdout)]
    if not found:
        return None
    return {"rtt_p50_us": statistics.median(float(p50) for p50, _ in found),
            "rtt_p99_us": statistics.median(float(p99) for _, p99 in found),
            "lines": len(found)}
