#!/usr/bin/env python3
"""Table and figure of a Fig. 5 comparison (tools/run_mdp_comparison.sh): for every task, each
method's final greedy evaluation return (mean +- std over seeds, per seed), how many seeds reach
the task's reward threshold, the mean return over the whole learning curve (a sample-efficiency
summary), the training throughput, and paired per-seed comparisons against the first method.

Usage: /usr/bin/python3 tools/mdp_comparison_report.py DIR [--algos A,B,...] [--envs E,F,...]
DIR holds DIR/<env>/<algo>/{summary.json,curves.csv}. Writes DIR/summary.md and DIR/fig5.png.
Exit status: 0 done, 1 matplotlib missing, 2 a run folder is missing or malformed."""
import argparse
import os
import statistics
import sys

from bench_run_folder import load_run

NAMES = {"bnl-ids": "BNL-IDS", "bnl-ts": "BDQN (BNL-TS)", "boot-dqn": "BootDQN",
         "boot-ids": "BootIDS", "dqn": "DQN"}


def fail(message):
    print(f"mdp_comparison_report.py: {message}", file=sys.stderr)
    sys.exit(2)


def load_comparison_run(folder):
    summary, curve = load_run(folder, "mdp_comparison_report.py")
    try:
        finals = [s["final_return"] for s in summary["per_seed"]]
        rates = [s["steps_per_second"] for s in summary["per_seed"]]
    except (KeyError, TypeError) as e:
        fail(f"{folder} is malformed: no per-seed {e}")
    return {"summary": summary, "curve": curve, "finals": finals, "rates": rates,
            "auc": [statistics.fmean(c) for c in curve["per_seed"]]}


def paired(a, b):
    """Seeds where a > b, a == b, a < b (the same seed index is the same environment stream)."""
    wins = sum(x > y for x, y in zip(a, b))
    ties = sum(x == y for x, y in zip(a, b))
    return wins, ties, len(a) - wins - ties


def fmt(x):
    return f"{x:.1f}" if abs(x) >= 10 else f"{x:.3g}"


def table(env, runs, algos):
    threshold = runs[algos[0]]["summary"]["reward_threshold"]
    steps = runs[algos[0]]["summary"]["steps"]
    lines = [f"### {env} ({steps} steps, reward noise, threshold {fmt(threshold)})", "",
             "| method | final return | reach threshold | per seed | mean over the curve "
             "| steps/s (median) |",
             "|---|---|---|---|---|---|"]
    for algo in algos:
        r = runs[algo]
        finals = r["finals"]
        sd = statistics.stdev(finals) if len(finals) > 1 else 0.0
        reached = sum(f >= threshold for f in finals)
        lines.append(
            f"| {NAMES.get(algo, algo)} | {fmt(statistics.fmean(finals))} ± {fmt(sd)} "
            f"| {reached} / {len(finals)} | {' / '.join(fmt(f) for f in finals)} "
            f"| {fmt(statistics.fmean(r['auc']))} | {statistics.median(r['rates']):.0f} |")
    first = algos[0]
    for algo in algos[1:]:
        w, t, l = paired(runs[first]["finals"], runs[algo]["finals"])
        aw, at, al = paired(runs[first]["auc"], runs[algo]["auc"])
        lines.append("")
        lines.append(f"{NAMES.get(first, first)} against {NAMES.get(algo, algo)}, per seed: final "
                     f"return {w} higher / {t} equal / {l} lower; mean over the curve {aw} / "
                     f"{at} / {al}.")
    return "\n".join(lines) + "\n"


def plot(folder, envs, algos, runs_by_env):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("mdp_comparison_report.py: matplotlib is missing; install python3-matplotlib and "
              "use /usr/bin/python3", file=sys.stderr)
        sys.exit(1)
    fig, axes = plt.subplots(2, len(envs), figsize=(4.2 * len(envs), 7), squeeze=False)
    for col, env in enumerate(envs):
        for algo in algos:
            c = runs_by_env[env][algo]["curve"]
            lo = [m - s for m, s in zip(c["mean"], c["std"])]
            hi = [m + s for m, s in zip(c["mean"], c["std"])]
            for row, x in ((0, c["step"]), (1, c["seconds"])):
                ax = axes[row][col]
                line, = ax.plot(x, c["mean"], label=NAMES.get(algo, algo))
                ax.fill_between(x, lo, hi, alpha=0.2, color=line.get_color())
        axes[0][col].set_title(env)
        axes[0][col].set_xlabel("environment steps")
        axes[1][col].set_xlabel("training wall time per seed [s]")
        for row in (0, 1):
            axes[row][col].grid(alpha=0.3)
    axes[0][0].set_ylabel("greedy evaluation return")
    axes[1][0].set_ylabel("greedy evaluation return")
    axes[0][0].legend(fontsize=8)
    seeds = len(runs_by_env[envs[0]][algos[0]]["finals"])
    fig.suptitle(f"Fig. 5: MDP tasks with reward noise (variance 0.1 |r|), mean ± std over "
                 f"{seeds} seeds")
    fig.tight_layout()
    path = os.path.join(folder, "fig5.png")
    fig.savefig(path, dpi=110)
    return path


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder")
    p.add_argument("--algos", default="bnl-ids,bnl-ts,boot-dqn,boot-ids")
    p.add_argument("--envs",
                   default="CartPole-v1,Acrobot-v1,MountainCar-v0,LunarLander-v2,DoorKey-5x5")
    a = p.parse_args()
    algos = [x for x in a.algos.split(",") if x]
    envs = [x for x in a.envs.split(",") if x]
    if not algos or not envs:
        fail("--algos and --envs need at least one name each")
    runs_by_env = {env: {algo: load_comparison_run(os.path.join(a.folder, env, algo)) for algo in algos}
                   for env in envs}
    text = ["# Fig. 5 comparison", "",
            f"Methods: {', '.join(NAMES.get(x, x) for x in algos)}. Final return: the greedy "
            "evaluation at the last step. Mean over the curve: the mean of every evaluation of "
            "the run, per seed, then over seeds (higher = learnt earlier). Paired comparisons "
            "use the same seed (the same environment stream) for both methods. Steps/s are wall-clock "
            "rates under whatever else the machine ran; docs/benchmarks.md compares the agents' "
            "costs in one controlled session.", ""]
    for env in envs:
        text.append(table(env, runs_by_env[env], algos))
    with open(os.path.join(a.folder, "summary.md"), "w") as f:
        f.write("\n".join(text))
    path = plot(a.folder, envs, algos, runs_by_env)
    print(f"table: {os.path.join(a.folder, 'summary.md')}\nplot: {path}")


if __name__ == "__main__":
    main()
