#!/usr/bin/python3
"""Draw success per scene of the unseen suite (configs/scenarios/unseen/), one bar per policy.

Each POLICY argument is LABEL=TEMPLATE, where TEMPLATE is a run folder path with {scene} in place
of the scene's name (big_obstacles, ...); the success rate is the share of rows of
TEMPLATE/episodes.csv that ended in success. The suite's mean is added to each legend entry.

Usage: plot_unseen_success.py POLICY [POLICY ...] --out FILE [--title TEXT]
Example: plot_unseen_success.py 'lookahead gate=runs/{scene}_L' 'ORCA=runs/{scene}_orca' --out s.png
Needs matplotlib (python3-matplotlib).
Exit status: 0 written, 1 matplotlib missing, 2 bad input (one line on stderr).
"""

import argparse
import csv
import os
import sys

SCENES = ["big_obstacles", "dense_crossing", "diagonal_route", "fast_crossing", "late_ambush",
          "two_formations"]


def success_percent(folder):
    path = os.path.join(folder, "episodes.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "end" not in rows[0]:
        raise ValueError(f"{path}: no episodes with an 'end' column")
    return 100.0 * sum(r["end"] == "success" for r in rows) / len(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("policies", nargs="+", metavar="POLICY", help="LABEL=TEMPLATE with {scene}")
    parser.add_argument("--out", required=True, help="the PNG to write")
    parser.add_argument("--title", default="Unseen suite: success per scene")
    args = parser.parse_args()
    series = []
    try:
        for arg in args.policies:
            label, sep, template = arg.partition("=")
            if not sep or "{scene}" not in template:
                raise ValueError(f"'{arg}' is not LABEL=TEMPLATE with {{scene}} in TEMPLATE")
            series.append((label, [success_percent(template.format(scene=s)) for s in SCENES]))
    except (OSError, ValueError) as e:
        print(f"plot_unseen_success: {e}", file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_unseen_success: needs matplotlib (apt-get install python3-matplotlib)",
              file=sys.stderr)
        return 1
    fig, ax = plt.subplots(figsize=(10, 5.0))
    width = 0.8 / len(series)
    for i, (label, values) in enumerate(series):
        xs = [k + (i - (len(series) - 1) / 2) * width for k in range(len(SCENES))]
        mean = sum(values) / len(values)
        ax.bar(xs, values, width, label=f"{label} (mean {mean:.1f} %)")
    ax.set_xticks(range(len(SCENES)))
    ax.set_xticklabels([s.replace("_", "\n") for s in SCENES])
    ax.set_ylabel("success [%]")
    ax.set_ylim(0, 105)
    ax.axhline(90, color="grey", linewidth=0.8, linestyle=":")
    ax.set_title(args.title)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=9, frameon=False)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
