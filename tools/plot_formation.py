#!/usr/bin/python3
"""Results of the learned-formation experiment (tools/run_formation_experiment.sh).

Reads EXP_DIR/train/<algo>_seed<k>/ (episodes.csv, logs/episode_times.csv) and
EXP_DIR/eval/<pattern>/<policy>/metrics.json, and writes into EXP_DIR:
  training_curves.png  success rate and return per episode window, against episodes and against
                       training wall time, mean +- std over training seeds, one line per algorithm
  episodes_to.csv      per algorithm and seed: first episode whose trailing window reaches a
                       success rate (50 %, 80 %, 90 %)
  evaluation.md        the evaluation table (one row per pattern and policy)
With --run RUN_DIR instead, the curves of one learning run folder (what `swarm run` draws at its
end): RUN_DIR/plots/training_curves.png, the same panels for that run alone.
Usage: /usr/bin/python3 tools/plot_formation.py EXP_DIR [--window N]
       /usr/bin/python3 tools/plot_formation.py --run RUN_DIR [--window N]
"""
import argparse
import csv
import glob
import json
import os
import re
import statistics
import sys

from plot_labels import seeds_label, spread_label

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_formation.py: matplotlib is missing; install python3-matplotlib and use /usr/bin/python3")

ALGOS = ["bnl-ids", "bnl-ts", "dqn"]
POLICIES = ["consensus", "scripted", "orca", "dqn", "bnl-ts", "bnl-ids", "shipped"]
PATTERNS = ["opposite", "side", "spread"]
THRESHOLDS = [0.5, 0.8, 0.9]


def training_seconds(times):
    """{episode: training wall time at its end [s]}. episode_times.csv counts from the start of the
    command that played the episode, and a --resume starts again from 0, so each later command's
    times are added after the last time of the one before."""
    out, offset, previous = {}, 0.0, 0.0
    for episode in sorted(times):
        if times[episode] < previous:
            offset += previous
        previous = times[episode]
        out[episode] = offset + previous
    return out


def read_training(run_dir, window):
    rows = list(csv.DictReader(open(os.path.join(run_dir, "episodes.csv"))))
    if not rows:
        return None
    times_path = os.path.join(run_dir, "logs", "episode_times.csv")
    times = training_seconds(
        {int(r["episode"]): float(r["wall_seconds"]) for r in csv.DictReader(open(times_path))}) \
        if os.path.isfile(times_path) else {}
    success = [1.0 if r["end"] == "success" else 0.0 for r in rows]
    ret = [float(r["mean_return"]) for r in rows]
    out = {"episode": [], "success": [], "return": [], "seconds": []}
    for i in range(window - 1, len(rows)):
        out["episode"].append(int(rows[i]["episode"]) + 1)
        out["success"].append(sum(success[i - window + 1:i + 1]) / window)
        out["return"].append(sum(ret[i - window + 1:i + 1]) / window)
        out["seconds"].append(times.get(int(rows[i]["episode"]), float("nan")))
    return out


def mean_std(series):
    n = min(len(s) for s in series)
    mean = [statistics.fmean(s[i] for s in series) for i in range(n)]
    std = [statistics.pstdev([s[i] for s in series]) if len(series) > 1 else 0.0 for i in range(n)]
    return mean, std


def draw_training(runs, window, title, out):
    """The 2 x 2 panels (success rate and return against episodes and against wall time) of
    runs = {algo: [(seed, curve)]}, one line per algorithm, mean +- std over its seeds, saved to
    out. Returns the episodes_to.csv rows."""
    fig, axes = plt.subplots(2, 2, figsize=(12, 8))
    rows = []
    seeds = set()
    for algo in [a for a in ALGOS if a in runs] + [a for a in runs if a not in ALGOS]:
        curves = [c for _, c in runs[algo]]
        seeds.add(len(curves))
        for col, x_key in enumerate(["episode", "seconds"]):
            for row, y_key in enumerate(["success", "return"]):
                ax = axes[row][col]
                mean, std = mean_std([c[y_key] for c in curves])
                xs = mean_std([c[x_key] for c in curves])[0]
                label = f"{algo} ({seeds_label(len(curves))})"
                line, = ax.plot(xs, mean, label=label)
                ax.fill_between(xs, [m - s for m, s in zip(mean, std)],
                                [m + s for m, s in zip(mean, std)], color=line.get_color(), alpha=0.2)
        for seed, c in runs[algo]:
            first = []
            for t in THRESHOLDS:
                hit = next((e for e, s in zip(c["episode"], c["success"]) if s >= t), None)
                first.append(hit if hit is not None else "")
            rows.append([algo, seed] + first)
    axes[0][0].set_ylabel(f"success rate (trailing {window} episodes)")
    axes[1][0].set_ylabel(f"mean return per robot (trailing {window})")
    axes[1][0].set_xlabel("training episodes")
    axes[1][1].set_xlabel("training wall time [s]")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    axes[0][0].legend(loc="lower right", fontsize=8)
    spread = spread_label(max(seeds)) if len(seeds) == 1 else "mean ± std over each algorithm's seeds"
    fig.suptitle(f"{title}: {spread}")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return rows


def plot_training(exp, window):
    runs = {}
    for d in sorted(glob.glob(os.path.join(exp, "train", "*_seed*"))):
        m = re.match(r"(.+)_seed(\d+)$", os.path.basename(d))
        if m and os.path.isfile(os.path.join(d, "episodes.csv")):
            curve = read_training(d, window)
            if curve:
                runs.setdefault(m.group(1), []).append((int(m.group(2)), curve))
    if not runs:
        sys.exit(f"plot_formation.py: no training runs under {exp}/train")
    out = os.path.join(exp, "training_curves.png")
    rows = draw_training(runs, window, "Learning the formation correction over DDS "
                         "(Fig. 7 patterns mixed)", out)
    with open(os.path.join(exp, "episodes_to.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["algo", "seed"] + [f"first_episode_success_{int(100 * t)}" for t in THRESHOLDS])
        w.writerows(rows)
    print(out)


def plot_run(run_dir, window):
    """RUN_DIR/plots/training_curves.png of one learning run (config.yaml names its policy, seed
    and scenario). The window shrinks to a fifth of a short run's episodes (at least 1)."""
    path = os.path.join(run_dir, "episodes.csv")
    if not os.path.isfile(path):
        sys.exit(f"plot_formation.py: {run_dir} has no episodes.csv")
    episodes = sum(1 for _ in open(path)) - 1
    if episodes < 1:
        sys.exit(f"plot_formation.py: {path} has no episodes")
    window = min(window, max(1, episodes // 5))
    config = run_config(run_dir)
    algo = config.get("policy", "learned")
    seed = config.get("seed", 0)
    out = os.path.join(run_dir, "plots", "training_curves.png")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    draw_training({algo: [(seed, read_training(run_dir, window))]}, window,
                  f"Training {algo} on {config.get('scenario', '?')}, seed {seed}", out)
    print(out)


def run_config(run_dir):
    """run.policy, run.seed and scenario.name of RUN_DIR/config.yaml, read line by line (the
    file swarm writes has one key per line; python3-yaml may be missing)."""
    found, section = {}, None
    path = os.path.join(run_dir, "config.yaml")
    for line in open(path) if os.path.isfile(path) else []:
        if line and not line[0].isspace():
            section = line.split(":")[0].strip()
            continue
        if line.startswith("   "):  # deeper than the section's own keys
            continue
        key, _, value = line.strip().partition(":")
        value = value.split("#")[0].strip().strip("\"'")
        if section == "run" and key in ("policy", "seed"):
            found[key] = value
        elif section == "scenario" and key == "name":
            found["scenario"] = value
    return found


def fmt(values, scale=1.0, digits=3, unit=""):
    """mean (+- std over training seeds when there are several) of the non-null values."""
    xs = [scale * v for v in values if v is not None]
    if not xs:
        return "-"
    if len(xs) == 1:
        return f"{xs[0]:.{digits}f}{unit}"
    return f"{statistics.fmean(xs):.{digits}f} ± {statistics.stdev(xs):.{digits}f}{unit}"


def evaluation_table(exp):
    """One row per pattern and policy; a learned policy's row is the mean (+- std) over the
    policies of its training seeds (eval/<pattern>/<algo>_seed<k>/)."""
    lines = ["| pattern | policy | seeds | success | collision | timeout | time to goal [s] | "
             "formation error [m] | min separation [m] |",
             "|---|---|---|---|---|---|---|---|---|"]
    found = False
    for pattern in PATTERNS:
        for policy in POLICIES:
            paths = sorted(glob.glob(os.path.join(exp, "eval", pattern, policy, "metrics.json")) +
                           glob.glob(os.path.join(exp, "eval", pattern, f"{policy}_seed*",
                                                  "metrics.json")))
            if not paths:
                continue
            found = True
            ms = [json.load(open(q)) for q in paths]
            def col(key):
                return [m[key] for m in ms]
            lines.append(
                f"| {pattern} | {policy} | {len(ms)} | {fmt(col('success_rate'), 100, 1, ' %')} | "
                f"{fmt(col('collision_rate'), 100, 1, ' %')} | {fmt(col('timeout_rate'), 100, 1, ' %')} | "
                f"{fmt(col('mean_time_to_goal_s'), 1, 2)} | {fmt(col('mean_formation_error_m'))} | "
                f"{fmt(col('min_separation_m'))} |")
    if not found:
        return None
    out = os.path.join(exp, "evaluation.md")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(out)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("exp_dir", nargs="?")
    p.add_argument("--run", metavar="RUN_DIR", help="plot one learning run folder instead")
    p.add_argument("--window", type=int, default=50)
    a = p.parse_args()
    if a.run is not None:
        if a.exp_dir is not None:
            sys.exit("plot_formation.py: give EXP_DIR or --run RUN_DIR, not both")
        if not os.path.isdir(a.run):
            sys.exit(f"plot_formation.py: {a.run} is not a folder")
        plot_run(a.run, a.window)
        return
    if a.exp_dir is None or not os.path.isdir(a.exp_dir):
        sys.exit(f"plot_formation.py: {a.exp_dir} is not a folder")
    if os.path.isdir(os.path.join(a.exp_dir, "train")):
        plot_training(a.exp_dir, a.window)
    if evaluation_table(a.exp_dir) is None and not os.path.isdir(os.path.join(a.exp_dir, "train")):
        sys.exit(f"plot_formation.py: nothing to plot in {a.exp_dir} (no train/ or eval/)")


if __name__ == "__main__":
    main()
