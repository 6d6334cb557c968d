"""One measured point of the scaling sweep: `swarm run` of a scenario with a given transport,
robots per process K, episodes and step cap, and what it cost (process_probe.py) and sent
(net_namespace.py, DDS only).

The derived config is the scenario with scenario.max_steps capped (so that every episode, which
the consensus policy ends at the first collision, lasts exactly `max_steps` ticks when the cap is
below the scenario's shortest episode), run.episodes and run.policy set, and for DDS
runtime.network_isolation: off plus deployment.robots_per_process: K. Isolation is off because
the run already lives in a namespace of its own, the one whose `lo` is counted.
"""

import json
import os
import shutil
import tempfile
import time

import yaml

from net_namespace import lo_delta, loopback_namespace
from process_probe import run_measured, value_at


def robot_count(config):
    return sum(len(f["robots"]) for f in config["scenario"]["formations"])


def scenario_k(config):
    return int(config.get("deployment", {}).get("robots_per_process", 1))


def derived_config(config, transport, k, episodes, max_steps, discovery_timeout_s=None):
    c = json.loads(json.dumps(config))  # deep copy of plain YAML data
    if discovery_timeout_s is not None:
        c["runtime"]["discovery_timeout_s"] = discovery_timeout_s
    c["scenario"]["max_steps"] = min(int(c["scenario"]["max_steps"]), max_steps)
    c["run"]["episodes"] = episodes
    c["run"]["policy"] = "consensus"
    c["runtime"]["mode"] = "lockstep"
    if transport == "dds":
        c["runtime"]["network_isolation"] = "off"
        c.setdefault("deployment", {})["robots_per_process"] = k
    return c


def _loop_window(run_dir, metrics, t_wall0):
    """(start, end) of the tick loop in seconds since the launch: it ends when the last line of
    logs/episode_times.csv was written (flushed after every episode) and lasted the world's
    loop_seconds (DDS) or RunInproc's wall_seconds, ticks / ticks_per_second (in process: the
    metrics' wall_seconds there also holds the setup)."""
    stats_path = os.path.join(run_dir, "logs", "world_stats.json")
    if os.path.exists(stats_path):
        with open(stats_path) as f:
            loop_s = json.load(f)["loop_seconds"]
    else:
        loop_s = metrics["ticks"] / metrics["ticks_per_second"]
    end_wall = os.stat(os.path.join(run_dir, "logs", "episode_times.csv")).st_mtime
    end = end_wall - t_wall0
    return end - loop_s, end


def _tail(path, lines):
    """The last lines of a log, joined (the run folder is removed afterwards)."""
    try:
        with open(path, errors="replace") as f:
            return " | ".join(f.read().strip().splitlines()[-lines:])
    except OSError:
        return ""


def _window_delta(samples, column, window):
    a, b = value_at(samples, column, window[0]), value_at(samples, column, window[1])
    return None if a is None or b is None else b - a


def measure_point(swarm, config, transport, k, episodes, max_steps, timeout_s, period_s, tag,
                  discovery_timeout_s=None):
    """Returns a dict of figures (see scale_sweep.py's docstring for their meaning) or, for a run
    that failed, {'error': ...}."""
    robots = robot_count(config)
    tmp = tempfile.mkdtemp(prefix=f"bnl-scale-{transport}-{robots}-")
    try:
        config_path = os.path.join(tmp, "config.yaml")
        with open(config_path, "w") as f:
            yaml.safe_dump(derived_config(config, transport, k, episodes, max_steps,
                                          discovery_timeout_s), f,
                           sort_keys=False)
        run_dir = os.path.join(tmp, "run")
        argv = [swarm, "run", config_path, "--out", run_dir, "--transport", transport,
                "--policy", "consensus", "--progress", "off"]
        log_path = os.path.join(tmp, "swarm.log")
        load = os.getloadavg()[0]
        if transport == "inproc":  # one short single-process loop: sample it finely
            period_s = min(period_s, 0.02)
        if transport == "dds":
            with loopback_namespace(tag) as ns:
                lo_before = ns.lo_counters()
                t_wall0 = time.time()
                probe = run_measured(ns.command(argv), timeout_s, period_s, log_path,
                                     net_inode=ns.inode())
                lo = lo_delta(lo_before, ns.lo_counters())
        else:
            lo = None
            t_wall0 = time.time()
            probe = run_measured(argv, timeout_s, period_s, log_path)
        if probe["returncode"] != 0:
            why = "timed out" if probe["timed_out"] else f"exit {probe['returncode']}"
            tails = [_tail(log_path, 2), _tail(os.path.join(run_dir, "logs", "world.log"), 2)]
            return {"error": f"{why}: {' | '.join(t for t in tails if t)}"}
        try:
            with open(os.path.join(run_dir, "metrics.json")) as f:
                m = json.load(f)
            window = _loop_window(run_dir, m, t_wall0)
        except (OSError, ValueError, KeyError, ZeroDivisionError) as e:
            return {"error": f"run folder unreadable: {e}"}
        samples = probe["samples"]
        ticks = m["ticks"]
        robot_ticks = robots * ticks
        # DDS: the cumulative tree CPU (reaped children included, 10 ms per process), since an
        # agent that exits inside the window takes its time out of the live sum; in process:
        # the live threads' CPU at ns resolution, for a loop that may last a fraction of a second.
        loop_cpu = _window_delta(samples, 2 if transport == "dds" else 5, window)
        in_run = [s for s in samples if s[0] <= window[1] + period_s]
        point = {
            "robots": robots,
            "transport": transport,
            "k": k if transport == "dds" else robots,
            "processes": m["processes"],
            "sampled_processes": probe["max_processes"],
            "episodes": m["episodes"],
            "ticks": ticks,
            "ticks_per_second": m["ticks_per_second"],
            "mean_tick_us": 1e6 / m["ticks_per_second"] if m["ticks_per_second"] else None,
            "wall_s": probe["wall_s"],
            "loop_start_s": window[0],
            "loop_s": window[1] - window[0],
            "cpu_s": probe["cpu_s"],
            "sampled_cpu_s": probe["sampled_cpu_s"],
            "root_cpu_s": probe["root_cpu_s"],
            "cpu_us_per_robot_tick": probe["cpu_s"] * 1e6 / robot_ticks,
            "loop_cpu_us_per_robot_tick":
                loop_cpu * 1e6 / robot_ticks if loop_cpu is not None else None,
            "peak_rss_mib": max((s[1] for s in in_run), default=0) / 1024.0,
            "peak_rss_any_mib": (probe["peak_rss_kib"] or 0) / 1024.0,
            "load_before": load,
            "post_run_plot": _tail(os.path.join(run_dir, "logs", "plot.log"), 1),
        }
        if transport == "dds":
            d = m["dds"]
            loop_bytes = _window_delta(samples, 3, window)
            loop_packets = _window_delta(samples, 4, window)
            point.update({
                "tick_p50_us": d["tick_latency_p50_us"],
                "tick_p99_us": d["tick_latency_p99_us"],
                "discovery_s": d["discovery_seconds"],
                "held_commands": d["held_commands"],
                "lo_tx_bytes": lo["tx_bytes"],
                "lo_tx_packets": lo["tx_packets"],
                "lo_rx_bytes": lo["rx_bytes"],
                "bytes_per_tick": lo["tx_bytes"] / ticks,
                "packets_per_tick": lo["tx_packets"] / ticks,
                "loop_bytes_per_tick": loop_bytes / ticks if loop_bytes is not None else None,
                "loop_packets_per_tick":
                    loop_packets / ticks if loop_packets is not None else None,
                "network_isolation": d["network_isolation"],
            })
        return point
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
