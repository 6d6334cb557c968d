#!/usr/bin/env python3
"""The lambda sensitivity of BNL-IDS on one task (the Fig. 4 analogue for MDPs): the final greedy
return and the mean over every evaluation along the run, against the IDS lambda of Eq. 10, one dot
per seed and the mean over seeds.

Usage: /usr/bin/python3 tools/plot_lambda_sensitivity.py RUN_DIR [RUN_DIR ...] --out FILE
Each RUN_DIR is a `bnl-bench mdp --algo bnl-ids` folder (summary.json, curves.csv) of one lambda
(read from summary.json's config.ids_lambda); all must be on the same env. Prints a Markdown table
(lambda, final return per seed and mean, mean of evaluations) and the plot's path."""
import argparse
import csv
import json
import os
import statistics
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_lambda_sensitivity.py: matplotlib is missing; install python3-matplotlib and "
             "use /usr/bin/python3")


def load(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(run_dir, "curves.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    seeds = [k for k in rows[0] if k.startswith("seed_")]
    speed = [statistics.fmean(float(r[k]) for r in rows) for k in seeds]
    finals = [p["final_return"] for p in s["per_seed"]]
    return s["env"], s["config"]["ids_lambda"], finals, speed


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="+")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    points = sorted((load(r) for r in a.runs), key=lambda x: x[1])
    envs = {e for e, *_ in points}
    if len(envs) != 1:
        sys.exit(f"plot_lambda_sensitivity.py: the runs are on several envs: {sorted(envs)}")
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, index, name in ((axes[0], 2, "final greedy return"),
                            (axes[1], 3, "mean of the evaluations (learning speed)")):
        for _, lam, *values in points:
            ys = values[index - 2]
            ax.scatter([lam] * len(ys), ys, color="tab:blue", alpha=0.5, s=18)
        ax.plot([q[1] for q in points], [statistics.fmean(q[index]) for q in points],
                color="tab:blue", marker="o", label="mean over seeds")
        ax.set_xscale("log")
        ax.set_xlabel("IDS lambda (Eq. 10)")
        ax.set_title(name, fontsize=10)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    seeds = len(points[0][2])
    fig.suptitle(f"{envs.pop()}: BNL-IDS against lambda ({seeds} seed{'s' if seeds != 1 else ''} "
                 "each, dots per seed)")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print("| lambda | final return per seed | mean | mean of evaluations |")
    print("|---|---|---|---|")
    for _, lam, finals, speed in points:
        print(f"| {lam:g} | {' / '.join(f'{v:.3g}' for v in finals)} | "
              f"{statistics.fmean(finals):.3f} | {statistics.fmean(speed):.3f} |")
    print(a.out)


if __name__ == "__main__":
    main()
