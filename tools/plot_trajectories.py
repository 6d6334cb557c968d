#!/usr/bin/python3
"""Draw a run folder's trajectories in the style of the paper's Fig. 7.

One panel per episode (the first N, default 3): every body's path (formation robots solid in blue
shades, dynamic obstacles dashed in red shades), a circle at each start (with the body's id, up to
64 bodies), a small dot at each end of a path, a star at each robot's goal, the bodies' discs at a
few time instants (fainter for earlier times), the arena walls, and a red X on every robot that
ended its episode in a collision.
The figure title names the scenario, policy, seed and transport (and "showing N of M episodes"
when it shows fewer than the run has); each panel's title gives the episode's outcome from
episodes.csv. Every panel has the same, equal axes.

Usage: plot_trajectories.py RUN_DIR [--episodes N] [--instants K] [--out FILE]
Writes RUN_DIR/plots/trajectories.png unless --out is given. Needs matplotlib
(python3-matplotlib); walls and goals need python3-yaml to read config.yaml.
Exit status: 0 written, 1 matplotlib missing, 2 bad input (one line on stderr).
"""

import argparse
import csv
import json
import math
import os
import sys
from collections import defaultdict

DEFAULT_RADIUS_M = 0.1  # paper VII-D safe radius, used when config.yaml cannot be read
MAX_LABELLED_BODIES = 64  # above this, body ids at the starts are unreadable: left out
TRAJECTORY_HEADER = ["episode", "tick", "robot_id", "kind", "x", "y", "vx", "vy", "heading"]


class InputError(Exception):
    """A missing or malformed input file (exit 2)."""


def fail(message, status):
    print(f"plot_trajectories: {message}", file=sys.stderr)
    return status


def read_trajectories(path, wanted, count_all):
    """{episode: {body_id: {"kind", "t", "x", "y"}}} for the first `wanted` episodes, and the
    number of episodes in the file (read to its end only if count_all)."""
    episodes = defaultdict(dict)
    seen = []
    try:
        f = open(path, newline="")
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}") from None
    with f:
        reader = csv.DictReader(f)
        if reader.fieldnames != TRAJECTORY_HEADER:
            raise InputError(f"{path}: header is {reader.fieldnames}, expected {TRAJECTORY_HEADER}")
        for line, row in enumerate(reader, start=2):
            try:
                episode = int(row["episode"])
                if not seen or seen[-1] != episode:
                    seen.append(episode)
                if len(seen) > wanted:
                    if not count_all:
                        break
                    continue
                bodies = episodes[episode]
                body = bodies.setdefault(
                    int(row["robot_id"]), {"kind": row["kind"], "t": [], "x": [], "y": []}
                )
                body["t"].append(int(row["tick"]))
                body["x"].append(float(row["x"]))
                body["y"].append(float(row["y"]))
            except (TypeError, ValueError):
                raise InputError(f"{path}:{line}: malformed row") from None
    return episodes, len(seen)


def read_outcomes(run_dir):
    """{episode: (end, ticks)} from episodes.csv ({} if it is missing)."""
    path = os.path.join(run_dir, "episodes.csv")
    if not os.path.exists(path):
        return {}
    outcomes = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            try:
                outcomes[int(row["episode"])] = (row["end"], int(row["ticks"]))
            except (KeyError, TypeError, ValueError):
                raise InputError(f"{path}: malformed row {row}") from None
    return outcomes


def read_layout(run_dir):
    """The scenario from config.yaml: name, policy, seed, goals and radii by robot id, obstacle
    radius, arena (w, h, walls) or None. Missing pieces are None or empty (with a warning)."""
    layout = {"scenario": None, "policy": None, "seed": None, "goals": {}, "radii": {},
              "obstacle_radius": DEFAULT_RADIUS_M, "arena": None, "boxes": []}
    path = os.path.join(run_dir, "config.yaml")
    try:
        import yaml  # python3-yaml

        with open(path) as f:
            config = yaml.safe_load(f)
        scenario = config["scenario"]
    except ImportError:
        print("plot_trajectories: python3-yaml missing: no walls or goals drawn", file=sys.stderr)
        return layout
    except (OSError, KeyError, TypeError, ValueError) as e:
        print(f"plot_trajectories: {path} unreadable ({e}): no walls or goals drawn",
              file=sys.stderr)
        return layout
    run = config.get("run", {})
    layout["scenario"] = scenario.get("name")
    layout["policy"] = run.get("policy")
    layout["seed"] = run.get("seed")
    robot_id = 0
    for formation in scenario["formations"]:
        gx, gy = formation.get("goal_m", [0.0, 0.0])
        for robot in formation["robots"]:
            ox, oy = robot.get("offset_m", [0.0, 0.0])
            layout["goals"][robot_id] = (gx + ox, gy + oy)
            layout["radii"][robot_id] = robot.get("radius_m", DEFAULT_RADIUS_M)
            robot_id += 1
    layout["obstacle_radius"] = scenario.get("obstacles", {}).get("radius_m", DEFAULT_RADIUS_M)
    arena = scenario.get("arena", {})
    if arena.get("width_m") and arena.get("height_m"):
        layout["arena"] = (arena["width_m"], arena["height_m"], arena.get("walls", True))
    layout["boxes"] = [(b["center_m"], b["size_m"]) for b in scenario.get("static_boxes", [])]
    return layout


def read_transport(run_dir):
    try:
        with open(os.path.join(run_dir, "metrics.json")) as f:
            return json.load(f).get("transport")
    except (OSError, ValueError, AttributeError):
        return None


def radius_of(layout, body_id, kind):
    if kind == "robot":
        return layout["radii"].get(body_id, DEFAULT_RADIUS_M)
    return layout["obstacle_radius"]


def colliding_robots(bodies, layout):
    """Robots whose disc overlaps another body, a wall or a box at the final tick (the robot
    closest to contact if none overlaps, e.g. without config.yaml's radii)."""
    last = {i: (b["x"][-1], b["y"][-1], radius_of(layout, i, b["kind"])) for i, b in bodies.items()}
    hits = []
    closest = (math.inf, None)
    for i, b in bodies.items():
        if b["kind"] != "robot":
            continue
        x, y, r = last[i]
        clearance = math.inf
        for j, (xj, yj, rj) in last.items():
            if j != i:
                clearance = min(clearance, math.hypot(x - xj, y - yj) - r - rj)
        if layout["arena"] and layout["arena"][2]:
            w, h, _ = layout["arena"]
            clearance = min(clearance, w / 2 - abs(x) - r, h / 2 - abs(y) - r)
        for (cx, cy), (sx, sy) in layout.get("boxes", []):
            dx = max(abs(x - cx) - sx / 2, 0.0)
            dy = max(abs(y - cy) - sy / 2, 0.0)
            clearance = min(clearance, math.hypot(dx, dy) - r)
        if clearance < 0:
            hits.append(i)
        closest = min(closest, (clearance, i))
    return hits or ([closest[1]] if closest[1] is not None else [])


def bounds(episodes, shown, layout, pad=0.3):
    xs, ys = [], []
    for episode in shown:
        for b in episodes[episode].values():
            xs += b["x"]
            ys += b["y"]
    xs += [g[0] for g in layout["goals"].values()]
    ys += [g[1] for g in layout["goals"].values()]
    if layout["arena"]:
        w, h, _ = layout["arena"]
        xs += [-w / 2, w / 2]
        ys += [-h / 2, h / 2]
    return (min(xs) - pad, max(xs) + pad), (min(ys) - pad, max(ys) + pad)


def plot_episode(plt, ax, episode, bodies, layout, outcome, instants, limits):
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.patches import Circle, Rectangle

    robots = sorted(i for i, b in bodies.items() if b["kind"] == "robot")
    obstacles = sorted(i for i, b in bodies.items() if b["kind"] != "robot")
    blues = plt.get_cmap("winter")
    reds = plt.get_cmap("autumn")
    last_tick = max(max(b["t"]) for b in bodies.values())
    marks = sorted({round(last_tick * k / max(instants - 1, 1)) for k in range(instants)})
    if layout["arena"]:
        w, h, walls = layout["arena"]
        ax.add_patch(Rectangle((-w / 2, -h / 2), w, h, fill=False, ec="0.35",
                               lw=2.5 if walls else 0.8, ls="-" if walls else "--"))
    for (cx, cy), (sx, sy) in layout.get("boxes", []):
        ax.add_patch(Rectangle((cx - sx / 2, cy - sy / 2), sx, sy, color="0.6"))
    # One collection per kind of mark (not an artist per body): a 1024-robot run has 1152
    # bodies, and an artist each made the figure take about a minute.
    label_ids = len(bodies) <= MAX_LABELLED_BODIES
    paths, path_colors, path_styles = [], [], []
    starts, ends, goals, discs = ([], []), ([], []), ([], []), ([], [])
    for group, cmap in ((robots, blues), (obstacles, reds)):
        for n, body_id in enumerate(group):
            b = bodies[body_id]
            color = cmap(n / max(len(group) - 1, 1) * 0.8)
            is_robot = b["kind"] == "robot"
            radius = radius_of(layout, body_id, b["kind"])
            paths.append(list(zip(b["x"], b["y"])))
            path_colors.append(color)
            path_styles.append("-" if is_robot else "--")
            starts[0].append((b["x"][0], b["y"][0]))
            starts[1].append(color)
            ends[0].append((b["x"][-1], b["y"][-1]))
            ends[1].append(color)
            if label_ids:
                ax.annotate(str(body_id), (b["x"][0], b["y"][0]), fontsize=7, color=color,
                            xytext=(3, 3), textcoords="offset points")
            index = {t: k for k, t in enumerate(b["t"])}
            for m in marks:
                if m in index:
                    k = index[m]
                    alpha = 0.15 + 0.6 * (m / max(last_tick, 1))
                    discs[0].append(Circle((b["x"][k], b["y"][k]), radius))
                    discs[1].append(color[:3] + (alpha,))
            if is_robot and body_id in layout["goals"]:
                goals[0].append(layout["goals"][body_id])
                goals[1].append(color)
    ax.add_collection(PatchCollection(discs[0], facecolors=discs[1], linewidths=0))
    ax.add_collection(LineCollection(paths, colors=path_colors, linestyles=path_styles, lw=1.2))
    for (points, colors), marker, size, filled in ((starts, "o", 4, False), (ends, ".", 5, True),
                                                   (goals, "*", 8, True)):
        if points:
            xs, ys = zip(*points)
            ax.scatter(xs, ys, s=size ** 2, marker=marker, zorder=3,
                       facecolors=colors if filled else "none", edgecolors=colors,
                       linewidths=1.0 if not filled else 0)
    end = outcome[0] if outcome else "outcome unknown"
    if end == "collision":
        for i in colliding_robots(bodies, layout):
            ax.plot(bodies[i]["x"][-1], bodies[i]["y"][-1], "X", color="red", ms=12, mec="black",
                    mew=0.8, zorder=5)
    ax.set_xlim(*limits[0])
    ax.set_ylim(*limits[1])
    ax.set_aspect("equal")
    color = {"success": "green", "collision": "red", "timeout": "darkgoldenrod"}.get(end, "black")
    ax.set_title(f"episode {episode}: {end} after {last_tick} steps", fontsize=9, color=color)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.3)


def legend_handles():
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle, Patch

    return [
        Line2D([], [], color="tab:blue", lw=1.2, label="formation robot path"),
        Line2D([], [], color="tab:red", lw=1.2, ls="--", label="dynamic obstacle path"),
        Line2D([], [], ls="", marker="o", mfc="none", color="0.3", ms=5, label="start"),
        Line2D([], [], ls="", marker=".", color="0.3", ms=6, label="end of path"),
        Line2D([], [], ls="", marker="*", color="0.3", ms=8, label="goal"),
        Line2D([], [], ls="", marker="X", color="red", mec="black", ms=10, label="collision"),
        Patch(fc="0.6", alpha=0.45, label="body at a time instant (darker: later)"),
        Line2D([], [], color="0.35", lw=2.5, label="arena wall"),
    ]


def main(argv):
    parser = argparse.ArgumentParser(
        description=__doc__.splitlines()[0],
        epilog="Exit status: 0 written, 1 matplotlib missing, 2 bad input.")
    parser.add_argument("run_dir")
    parser.add_argument("--episodes", type=int, default=3,
                        help="panels: the first N episodes (default 3)")
    parser.add_argument("--instants", type=int, default=5,
                        help="time instants with discs (default 5)")
    parser.add_argument("--out", help="output file (default RUN_DIR/plots/trajectories.png)")
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.instants < 1:
        return fail("--episodes and --instants must be >= 1", 2)
    if not os.path.isdir(args.run_dir):
        return fail(f"{args.run_dir}: no such run folder", 2)
    try:
        import matplotlib

        matplotlib.use("Agg")
        matplotlib.rcParams["svg.fonttype"] = "none"  # an .svg keeps its text as text
        import matplotlib.pyplot as plt
    except ImportError:
        return fail(f"matplotlib is not available to {sys.executable} "
                    "(Debian: apt-get install python3-matplotlib)", 1)
    try:
        outcomes = read_outcomes(args.run_dir)
        episodes, seen = read_trajectories(os.path.join(args.run_dir, "trajectories.csv"),
                                           args.episodes, count_all=not outcomes)
    except InputError as e:
        return fail(str(e), 2)
    if not episodes:
        return fail(f"{os.path.join(args.run_dir, 'trajectories.csv')} has no rows", 2)
    layout = read_layout(args.run_dir)
    shown = sorted(episodes)
    total = len(outcomes) if outcomes else seen
    limits = bounds(episodes, shown, layout)
    cols = min(3, len(shown))
    rows = math.ceil(len(shown) / cols)
    width = limits[0][1] - limits[0][0]
    height = limits[1][1] - limits[1][0]
    panel = 4.2
    # At least 9 in wide, so the title and the legend fit above and below a single panel.
    fig, axes = plt.subplots(rows, cols, squeeze=False,
                             figsize=(max(panel * cols, 9.0), panel * rows * height / width + 1.4))
    for k, episode in enumerate(shown):
        plot_episode(plt, axes[k // cols][k % cols], episode, episodes[episode], layout,
                     outcomes.get(episode), args.instants, limits)
    for k in range(len(shown), rows * cols):
        axes[k // cols][k % cols].set_visible(False)
    parts = [layout["scenario"] or os.path.basename(os.path.normpath(args.run_dir)),
             f"policy {layout['policy'] or 'unknown'}",
             f"seed {layout['seed'] if layout['seed'] is not None else 'unknown'}",
             f"transport {read_transport(args.run_dir) or 'unknown'}"]
    subset = (f"showing {len(shown)} of {total} episodes" if len(shown) < total
              else f"all {total} episodes")
    fig.suptitle(", ".join(parts) + f"\n{subset}", fontsize=11)
    fig.legend(handles=legend_handles(), loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.07 if rows == 1 else 0.04, 1, 1))
    out = args.out or os.path.join(args.run_dir, "plots", "trajectories.png")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=120)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
