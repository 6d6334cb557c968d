#!/usr/bin/python3
"""Draw a run folder's trajectories.csv in the style of the paper's Fig. 7.

One panel per episode (the first few): every body's path, formation robots in blue shades and
dynamic obstacles in red shades, a circle at each start and a cross at each end (a star at each
formation robot's goal when config.yaml is readable), and the bodies' discs at a few time
instants, drawn fainter for earlier times.

Usage: plot_trajectories.py RUN_DIR [--episodes N] [--instants K] [--out FILE]
Writes RUN_DIR/plots/trajectories.png unless --out is given.
"""

import argparse
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

DEFAULT_RADIUS_M = 0.1  # paper VII-D safe radius, used when config.yaml cannot be read


def read_trajectories(path):
    """{episode: {body_id: {"kind": str, "t": [...], "x": [...], "y": [...]}}}"""
    episodes = defaultdict(dict)
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        expected = ["episode", "tick", "robot_id", "kind", "x", "y", "vx", "vy", "heading"]
        if reader.fieldnames != expected:
            raise ValueError(f"{path}: header is {reader.fieldnames}, expected {expected}")
        for row in reader:
            bodies = episodes[int(row["episode"])]
            body = bodies.setdefault(
                int(row["robot_id"]), {"kind": row["kind"], "t": [], "x": [], "y": []}
            )
            body["t"].append(int(row["tick"]))
            body["x"].append(float(row["x"]))
            body["y"].append(float(row["y"]))
    return episodes


def read_layout(run_dir):
    """(robot goals by id, robot radii by id, obstacle radius, arena (w, h)) from config.yaml."""
    path = os.path.join(run_dir, "config.yaml")
    try:
        import yaml  # optional: python3-yaml

        with open(path) as f:
            scenario = yaml.safe_load(f)["scenario"]
    except Exception:  # no config or no yaml module: plot without goals
        return {}, {}, DEFAULT_RADIUS_M, None
    goals, radii = {}, {}
    robot_id = 0
    for formation in scenario["formations"]:
        gx, gy = formation.get("goal_m", [0.0, 0.0])
        for robot in formation["robots"]:
            ox, oy = robot.get("offset_m", [0.0, 0.0])
            goals[robot_id] = (gx + ox, gy + oy)
            radii[robot_id] = robot.get("radius_m", DEFAULT_RADIUS_M)
            robot_id += 1
    obstacle_radius = scenario.get("obstacles", {}).get("radius_m", DEFAULT_RADIUS_M)
    arena = scenario.get("arena", {})
    return goals, radii, obstacle_radius, (arena.get("width_m"), arena.get("height_m"))


def plot_episode(ax, episode, bodies, layout, instants):
    goals, radii, obstacle_radius, arena = layout
    robots = sorted(i for i, b in bodies.items() if b["kind"] == "robot")
    obstacles = sorted(i for i, b in bodies.items() if b["kind"] != "robot")
    blues = plt.get_cmap("winter")
    reds = plt.get_cmap("autumn")
    last_tick = max(max(b["t"]) for b in bodies.values())
    marks = sorted({round(last_tick * k / max(instants - 1, 1)) for k in range(instants)})
    for group, cmap in ((robots, blues), (obstacles, reds)):
        for n, body_id in enumerate(group):
            b = bodies[body_id]
            color = cmap(n / max(len(group) - 1, 1) * 0.8)
            is_robot = b["kind"] == "robot"
            radius = radii.get(body_id, DEFAULT_RADIUS_M) if is_robot else obstacle_radius
            ax.plot(b["x"], b["y"], color=color, lw=1.2, ls="-" if is_robot else "--")
            ax.plot(b["x"][0], b["y"][0], "o", color=color, ms=4)
            ax.plot(b["x"][-1], b["y"][-1], "x", color=color, ms=5)
            ax.annotate(str(body_id), (b["x"][0], b["y"][0]), fontsize=7, color=color,
                        xytext=(3, 3), textcoords="offset points")
            for m in marks:
                if m in b["t"]:
                    k = b["t"].index(m)
                    alpha = 0.15 + 0.6 * (m / max(last_tick, 1))
                    ax.add_patch(Circle((b["x"][k], b["y"][k]), radius, color=color, alpha=alpha,
                                        lw=0))
            if is_robot and body_id in goals:
                ax.plot(*goals[body_id], "*", color=color, ms=7)
    if arena and arena[0] and arena[1]:
        w, h = arena
        ax.plot([-w / 2, w / 2, w / 2, -w / 2, -w / 2], [-h / 2, -h / 2, h / 2, h / 2, -h / 2],
                color="0.6", lw=0.8)
    # Frame the paths (the walls show only where the bodies come close to them).
    xs = [x for b in bodies.values() for x in b["x"]] + [g[0] for g in goals.values()]
    ys = [y for b in bodies.values() for y in b["y"]] + [g[1] for g in goals.values()]
    pad = 0.5
    ax.set_xlim(min(xs) - pad, max(xs) + pad)
    ax.set_ylim(min(ys) - pad, max(ys) + pad)
    ax.set_aspect("equal")
    ax.set_title(f"episode {episode} ({last_tick} steps)", fontsize=9)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.3)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--episodes", type=int, default=3, help="panels (first N episodes)")
    parser.add_argument("--instants", type=int, default=5, help="time instants with discs")
    parser.add_argument("--out", help="output file (default RUN_DIR/plots/trajectories.png)")
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.instants < 1:
        parser.error("--episodes and --instants must be >= 1")
    csv_path = os.path.join(args.run_dir, "trajectories.csv")
    try:
        episodes = read_trajectories(csv_path)
    except (OSError, ValueError) as e:
        print(f"plot_trajectories: {e}", file=sys.stderr)
        return 1
    if not episodes:
        print(f"plot_trajectories: {csv_path} has no rows", file=sys.stderr)
        return 1
    layout = read_layout(args.run_dir)
    shown = sorted(episodes)[: args.episodes]
    fig, axes = plt.subplots(len(shown), 1, figsize=(10, 3.6 * len(shown)), squeeze=False)
    for ax, episode in zip(axes[:, 0], shown):
        plot_episode(ax, episode, episodes[episode], layout, args.instants)
    fig.tight_layout()
    out = args.out or os.path.join(args.run_dir, "plots", "trajectories.png")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=120)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
