#!/usr/bin/env python3
"""Plots what the exploration did, per interval of training, from an exploration.csv: the one of a
`bnl-bench mdp` run (one row per seed and evaluation interval, x = environment steps) or of a
swarm learning run (one row per interval of episodes, x = the interval's last episode).

Usage: /usr/bin/python3 tools/plot_exploration.py EXPLORATION_CSV [--label NAME] [--out FILE]
The plot goes to plots/exploration.png beside the CSV unless --out names the file. Panels: distinct
states per episode (where the env has a discrete state), the share of decisions that left the
greedy action, and the medians of the chosen action's zeta^2 (Eq. 7), rho^2 (Eq. 12), b/(a-1) and
IDS ratio; each curve is the mean over seeds."""
import argparse
import csv
import math
import os
import statistics
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_exploration.py: matplotlib is missing; install python3-matplotlib and use "
             "/usr/bin/python3")

PANELS = [
    ("distinct_states_per_episode", "distinct states per episode", False),
    ("non_greedy_share", "share of non-greedy decisions", False),
    ("zeta2_p50", "median zeta² of the chosen action (Eq. 7)", True),
    ("rho2_p50", "median rho² of the chosen action (Eq. 12)", True),
    ("noise_variance_p50", "median b/(a-1) of the chosen action", True),
    ("ratio_p50", "median IDS ratio of the chosen action", True),
]


def load(path):
    """(x label, {column: {x: [value per seed]}}, seeds) of one exploration.csv."""
    table = {}
    seeds = set()
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        by_step = "step" in reader.fieldnames
        for row in reader:
            x = int(row["step"] if by_step else row["episode_to"])
            seeds.add(row.get("seed", "0"))
            for key, value in row.items():
                if key not in ("seed", "step", "episode_from", "episode_to", "decisions"):
                    table.setdefault(key, {}).setdefault(x, []).append(float(value))
    return ("environment steps" if by_step else "episode"), table, len(seeds)


def seed_mean(values):
    finite = [v for v in values if not math.isnan(v)]
    return statistics.fmean(finite) if finite else math.nan


def plot(runs, title, out, xlabel="environment steps"):
    """runs: [(label, table)] sharing one x axis. Returns out, or None when nothing was drawn."""
    fig, axes = plt.subplots(2, 3, figsize=(14, 7))
    drawn = False
    for label, table in runs:
        for ax, (column, name, log) in zip(axes.flat, PANELS):
            points = sorted((x, seed_mean(v)) for x, v in table.get(column, {}).items())
            points = [(x, y) for x, y in points if not math.isnan(y) and (y > 0 or not log)]
            if points:
                ax.plot(*zip(*points), marker=".", label=label)
                drawn = True
                if log:
                    ax.set_yscale("log")
            ax.set_title(name, fontsize=9)
    if not drawn:
        plt.close(fig)
        return None
    for ax in axes.flat:
        if not ax.lines:
            ax.text(0.5, 0.5, "not computed by this run", ha="center", va="center",
                    transform=ax.transAxes, color="grey")
        ax.grid(alpha=0.3)
        ax.set_xlabel(xlabel)
    fig.suptitle(title)
    axes.flat[1].legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv")
    p.add_argument("--label", default="")
    p.add_argument("--out")
    a = p.parse_args()
    xlabel, table, seeds = load(a.csv)
    out = a.out or os.path.join(os.path.dirname(os.path.abspath(a.csv)), "plots", "exploration.png")
    spread = f"mean over {seeds} seeds" if seeds > 1 else "one run"
    done = plot([(a.label or "run", table)], f"exploration per interval ({spread})", out, xlabel)
    if done:
        print(done)


if __name__ == "__main__":
    main()
