"""Tables and the plot of the scaling sweep (scale_sweep.py): points are the per-(robots,
transport, K) medians; the floor is the ddsperf round trip ({'rtt_p50_us', 'rtt_p99_us'})."""

import csv
import sys

CSV_COLUMNS = ("robots", "transport", "k", "processes", "runs", "failed_runs", "episodes",
               "ticks", "ticks_per_second", "tick_p50_us", "tick_p99_us", "mean_tick_us",
               "cpu_us_per_robot_tick", "loop_cpu_us_per_robot_tick", "discovery_s",
               "peak_rss_mib", "bytes_per_tick", "loop_bytes_per_tick", "packets_per_tick",
               "loop_packets_per_tick", "held_commands", "wall_s", "load_before")


def write_csv(path, points):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLUMNS, extrasaction="ignore")
        w.writeheader()
        for p in points:
            w.writerow({k: p.get(k) for k in CSV_COLUMNS})


def _num(v, digits=0):
    if v is None:
        return "-"
    if abs(v) >= 10000:
        return f"{v / 1000:.0f}k"
    return f"{v:.{digits}f}"


def _bytes(v):
    if v is None:
        return "-"
    if v >= 1e6:
        return f"{v / 1e6:.1f} M"
    if v >= 1e3:
        return f"{v / 1e3:.1f} k"
    return f"{v:.0f}"


def markdown_table(points, floor):
    lines = [
        "| robots | transport | K | processes | ticks | ticks/s | tick p50 / p99 µs "
        "| CPU-µs per robot-tick (run / loop) | discovery s | peak RSS MiB "
        "| bytes per tick (run / loop) | packets per tick (loop) | held | load |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for p in sorted(points, key=lambda p: (p["robots"], p["transport"], p["k"])):
        if p["transport"] == "dds":
            latency = f"{_num(p['tick_p50_us'])} / {_num(p['tick_p99_us'])}"
            wire = f"{_bytes(p['bytes_per_tick'])} / {_bytes(p['loop_bytes_per_tick'])}"
            packets = _num(p["loop_packets_per_tick"])
            discovery, held, k = _num(p["discovery_s"], 2), _num(p["held_commands"]), p["k"]
        else:
            latency = f"mean {_num(p['mean_tick_us'], 1)}"
            wire, packets, discovery, held, k = "0", "0", "-", "-", "-"
        lines.append(
            f"| {p['robots']} | {p['transport']} | {k} | {_num(p['processes'])} "
            f"| {_num(p['ticks'])} | {_num(p['ticks_per_second'], 1)} | {latency} "
            f"| {_num(p['cpu_us_per_robot_tick'], 1)} / {_num(p['loop_cpu_us_per_robot_tick'], 1)} "
            f"| {discovery} | {_num(p['peak_rss_mib'])} | {wire} | {packets} | {held} "
            f"| {_num(p['load_before'], 1)} |")
    if floor:
        lines += ["", f"ddsperf floor (same session): round trip median "
                      f"{floor['rtt_p50_us']:.1f} µs, p99 {floor['rtt_p99_us']:.1f} µs "
                      "(12-byte samples, loopback)."]
    return "\n".join(lines)


def _series(points, transport, key):
    """(robots, value) of the points of one transport, the best K per size for DDS."""
    best = {}
    for p in points:
        if p["transport"] != transport or p.get(key) is None:
            continue
        old = best.get(p["robots"])
        if old is None or p["ticks_per_second"] > old["ticks_per_second"]:
            best[p["robots"]] = p
    xs = sorted(best)
    return xs, [best[x][key] for x in xs]


def plot(path, points, floor):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot", file=sys.stderr)
        return
    fig, ax = plt.subplots(2, 3, figsize=(15, 8.4))
    panels = [
        (ax[0][0], "ticks / s", "throughput",
         [("dds", "ticks_per_second", "o-", "DDS"),
          ("inproc", "ticks_per_second", "s--", "in process")]),
        (ax[0][1], "µs", "tick latency",
         [("dds", "tick_p50_us", "o-", "DDS tick p50"),
          ("dds", "tick_p99_us", "^-", "DDS tick p99"),
          ("inproc", "mean_tick_us", "s--", "in process, mean tick")]),
        (ax[0][2], "CPU-µs per robot-tick", "CPU per robot-tick",
         [("dds", "cpu_us_per_robot_tick", "o-", "DDS, whole run"),
          ("dds", "loop_cpu_us_per_robot_tick", "o:", "DDS, tick loop"),
          ("inproc", "cpu_us_per_robot_tick", "s--", "in process, whole run"),
          ("inproc", "loop_cpu_us_per_robot_tick", "s:", "in process, tick loop")]),
        (ax[1][0], "s", "discovery (launch -> readiness barrier)",
         [("dds", "discovery_s", "o-", "DDS")]),
        (ax[1][1], "MiB", "peak RSS, sum over the run's processes",
         [("dds", "peak_rss_mib", "o-", "DDS"), ("inproc", "peak_rss_mib", "s--", "in process")]),
        (ax[1][2], "bytes per tick", "loopback traffic per tick (DDS)",
         [("dds", "bytes_per_tick", "o-", "whole run"),
          ("dds", "loop_bytes_per_tick", "o:", "tick loop")]),
    ]
    for a, ylabel, title, series in panels:
        for transport, key, style, label in series:
            xs, ys = _series(points, transport, key)
            if xs:
                a.plot(xs, ys, style, label=label)
        a.set_xscale("log", base=2)
        sizes = sorted({p["robots"] for p in points})
        a.set_xticks(sizes, [str(n) for n in sizes])
        a.minorticks_off()
        a.set_yscale("log")
        a.set_xlabel("robots")
        a.set_ylabel(ylabel)
        a.set_title(title)
        a.grid(alpha=0.3, which="both")
    if floor:
        ax[0][1].axhline(floor["rtt_p50_us"], color="grey", ls=":",
                         label=f"ddsperf round trip median ({floor['rtt_p50_us']:.0f} µs)")
        ax[0][0].axhline(1e6 / floor["rtt_p50_us"], color="grey", ls=":",
                         label="one ddsperf round trip per tick")
    for a in ax.flat:
        if a.get_legend_handles_labels()[0]:
            a.legend(fontsize=8)
    fig.suptitle("bnl-swarm scaling, lockstep, --policy consensus (DDS: best K per size)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
