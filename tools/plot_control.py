#!/usr/bin/env python3
"""Fig. 6 (paper §VII-C) from a tools/run_control_comparison.sh folder: DDPG against BDDPG on each
environment, evaluation return against environment steps (mean +- std over seeds), and a Markdown
table of the final returns with a per-seed paired comparison.

Usage: /usr/bin/python3 tools/plot_control.py OUT_DIR
Reads OUT_DIR/<env>/<algo>/{summary.json,curves.csv} (bnl-bench control runs); writes
OUT_DIR/fig6.png and OUT_DIR/summary.md."""
import math
import os
import sys

from bench_run_folder import load_run
from plot_labels import seeds_label, spread_label

ALGOS = ("ddpg", "bddpg")
# The paper's panel order; any other env found comes after these, by name.
PAPER_ORDER = ("Pendulum-v1", "SparsePendulum-v1", "MoreSparsePendulum-v1", "HalfCheetah-v4")


def mean_std(xs):
    m = sum(xs) / len(xs)
    var = sum((x - m) ** 2 for x in xs) / (len(xs) - 1) if len(xs) > 1 else 0.0
    return m, math.sqrt(var)


def envs_in(out_dir):
    found = [name for name in os.listdir(out_dir)
             if all(os.path.isdir(os.path.join(out_dir, name, a)) for a in ALGOS)]
    found.sort(key=lambda e: (PAPER_ORDER.index(e) if e in PAPER_ORDER else len(PAPER_ORDER), e))
    if not found:
        sys.exit(f"plot_control.py: {out_dir} holds no <env>/ddpg and <env>/bddpg runs")
    return found


def table(out_dir, envs, results):
    lines = [
        "# Fig. 6: DDPG vs BDDPG (bnl-bench control)",
        "",
        "Final evaluation return (noise-free policy, mean over the evaluation episodes), per seed and"
        " mean ± std (sample std) over seeds. Paired: BDDPG − DDPG on the same seed.",
        "",
        "| env | steps | algo | per seed | mean ± std | steps/s |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for env in envs:
        for algo in ALGOS:
            s = results[env][algo][0]
            finals = [p["final_return"] for p in s["per_seed"]]
            m, sd = mean_std(finals)
            lines.append(
                f"| {env} | {s['steps']} | {algo} | {', '.join(f'{x:.1f}' for x in finals)} | "
                f"{m:.1f} ± {sd:.1f} | {s['steps_per_second_mean']:.0f} |")
    lines += ["", "| env | BDDPG − DDPG per seed | mean | BDDPG better on |", "| --- | --- | --- | --- |"]
    for env in envs:
        d = {p["seed"]: p["final_return"] for p in results[env]["ddpg"][0]["per_seed"]}
        b = {p["seed"]: p["final_return"] for p in results[env]["bddpg"][0]["per_seed"]}
        seeds = sorted(set(d) & set(b))
        diffs = [b[k] - d[k] for k in seeds]
        wins = sum(1 for x in diffs if x > 0)
        lines.append(f"| {env} | {', '.join(f'{x:+.1f}' for x in diffs)} | "
                     f"{sum(diffs) / len(diffs):+.1f} | {wins} of {len(diffs)} seeds |")
    path = os.path.join(out_dir, "summary.md")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def plot(out_dir, envs, results):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_control.py: matplotlib is missing; install python3-matplotlib and use /usr/bin/python3")
    cols = 2 if len(envs) > 1 else 1
    rows = (len(envs) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5.5 * cols, 3.8 * rows), squeeze=False)
    for ax, env in zip(axes.flat, envs):
        for algo in ALGOS:
            s, c = results[env][algo]
            lo = [m - e for m, e in zip(c["mean"], c["std"])]
            hi = [m + e for m, e in zip(c["mean"], c["std"])]
            line, = ax.plot(c["step"], c["mean"], label=f"{algo.upper()} ({seeds_label(s['seeds'])})")
            ax.fill_between(c["step"], lo, hi, alpha=0.2, color=line.get_color())
        ax.set_title(env)
        ax.set_xlabel("environment steps")
        ax.set_ylabel("evaluation return")
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    for ax in list(axes.flat)[len(envs):]:
        ax.set_visible(False)
    seeds = max(results[env][algo][0]["seeds"] for env in envs for algo in ALGOS)
    fig.suptitle(f"DDPG vs BDDPG: evaluation return ({spread_label(seeds)})")
    fig.tight_layout()
    path = os.path.join(out_dir, "fig6.png")
    fig.savefig(path, dpi=110)
    return path


def main():
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if len(sys.argv) == 2 else 2)
    out_dir = sys.argv[1]
    envs = envs_in(out_dir)
    results = {e: {a: load_run(os.path.join(out_dir, e, a), "plot_control.py") for a in ALGOS} for e in envs}
    print(table(out_dir, envs, results))
    print(plot(out_dir, envs, results))


if __name__ == "__main__":
    main()
