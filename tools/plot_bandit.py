#!/usr/bin/python3
"""Plots and tables for the Mushroom bandit comparison (paper Figs. 2-4).

Given one `bnl-bench bandit` run folder (summary.json, regret.csv and, when present,
regret_per_seed.csv), draws that run's cumulative regret (mean +- std, one thin line per seed) to
RUN/plots/regret.png. Given a comparison folder, reads the run folders written by tools/run_bandit_comparison.sh (each holds the summary.json and
regret.csv of one `bnl-bench bandit` call):
  RESULTS/main/<algo>/            Fig. 2 and the summary and paired-comparison tables
  RESULTS/fig3/<algo>_k<K>/       Fig. 3: wall time and final regret vs network update interval K
  RESULTS/fig4/blr_m<M>/, lambda_<L>/   Fig. 4: BNL-IDS final regret vs posterior interval, lambda
Writes PNGs (prefix bandit_) into --figures and a Markdown report to RESULTS/summary.md (also
printed). Missing sweeps are skipped.
"""
import argparse
import csv
import json
import math
import os
import sys

from plot_labels import seeds_label

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_bandit.py: matplotlib is missing; install python3-matplotlib and use /usr/bin/python3")

ORDER = ["bnl-ids", "bnl-ts", "boot-ts", "bnn-ts", "greedy", "uniform"]
BAYESIAN = ["bnl-ids", "bnl-ts", "boot-ts", "bnn-ts"]


def load_summary(folder):
    path = os.path.join(folder, "summary.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def load_regret(folder):
    steps, mean, std = [], [], []
    with open(os.path.join(folder, "regret.csv")) as f:
        for row in csv.DictReader(f):
            steps.append(int(row["step"]))
            mean.append(float(row["mean"]))
            std.append(float(row["std"]))
    return steps, mean, std


def finals(summary):
    return {p["seed"]: p["final_pseudo_regret"] for p in summary["per_seed"]}


def paired(a, b):
    """Mean of a - b over common seeds, its standard error, wins of a (a < b), n."""
    seeds = sorted(set(a) & set(b))
    d = [a[s] - b[s] for s in seeds]
    n = len(d)
    if n == 0:
        return None
    mean = sum(d) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in d) / (n - 1)) if n > 1 else 0.0
    return mean, sd / math.sqrt(n), sum(1 for x in d if x < 0), n


def fig2(results, figures, lines):
    main = os.path.join(results, "main")
    summaries = {a: load_summary(os.path.join(main, a)) for a in ORDER}
    summaries = {a: s for a, s in summaries.items() if s is not None}
    if not summaries:
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for algo in summaries:
        steps, mean, std = load_regret(os.path.join(main, algo))
        ax.plot(steps, mean, label=algo)
        ax.fill_between(steps, [m - s for m, s in zip(mean, std)],
                        [m + s for m, s in zip(mean, std)], alpha=0.2)
    n = next(iter(summaries.values()))["seeds"]
    ax.set_xlabel("step")
    ax.set_ylabel("cumulative pseudo-regret")
    ax.set_title(f"Mushroom bandit, mean ± std over {n} seeds")
    ax.legend()
    ax.grid(alpha=0.3)
    top = max(s["final_mean"] + s["final_std"] for a, s in summaries.items() if a != "uniform")
    ax.set_ylim(0, 1.3 * top)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "bandit_regret.png"), dpi=120)
    plt.close(fig)

    lines.append(f"### Final cumulative regret after {next(iter(summaries.values()))['steps']} "
                 f"steps ({seeds_label(n)})\n")
    lines.append("| algo | pseudo-regret mean ± std | realised mean ± std | wall s/run | "
                 "collapsed runs | max dead units / width |")
    lines.append("|---|---|---|---|---|---|")
    for algo, s in summaries.items():
        dead = max(p["dead_units"] for p in s["per_seed"])
        width = s["per_seed"][0]["feature_units"]
        lines.append(f"| {algo} | {s['final_mean']:.1f} ± {s['final_std']:.1f} | "
                     f"{s['final_realised_mean']:.1f} ± {s['final_realised_std']:.1f} | "
                     f"{s['wall_seconds_mean']:.2f} | {s['collapsed_runs']} | {dead} / {width} |")
    lines.append("")
    lines.append("### Paired per-seed comparisons (final pseudo-regret, row minus column)\n")
    lines.append("Each cell: mean difference ± its standard error; wins = seeds where the row "
                 "method has the lower regret.\n")
    algos = [a for a in ORDER if a in summaries and a != "uniform"]
    lines.append("| row vs column | " + " | ".join(algos) + " |")
    lines.append("|---|" + "---|" * len(algos))
    f = {a: finals(summaries[a]) for a in algos}
    for a in algos:
        cells = []
        for b in algos:
            if a == b:
                cells.append("—")
                continue
            m, se, wins, n_pairs = paired(f[a], f[b])
            cells.append(f"{m:+.1f} ± {se:.1f} (wins {wins}/{n_pairs})")
        lines.append(f"| {a} | " + " | ".join(cells) + " |")
    lines.append("")


def fig3(results, figures, lines):
    base = os.path.join(results, "fig3")
    if not os.path.isdir(base):
        return
    intervals = [10, 25, 50, 100, 200]
    fig, (ax_t, ax_r) = plt.subplots(1, 2, figsize=(11, 4))
    rows = []
    for algo in BAYESIAN:
        ks, wall, reg, reg_sd = [], [], [], []
        for k in intervals:
            s = load_summary(os.path.join(base, f"{algo}_k{k}"))
            if s is None:
                continue
            ks.append(k)
            wall.append(s["wall_seconds_mean"])
            reg.append(s["final_mean"])
            reg_sd.append(s["final_std"])
            rows.append((algo, k, s))
        if ks:
            ax_t.plot(ks, wall, marker="o", label=algo)
            ax_r.errorbar(ks, reg, yerr=reg_sd, marker="o", capsize=3, label=algo)
    for ax in (ax_t, ax_r):
        ax.set_xscale("log")
        ax.set_xticks(intervals)
        ax.set_xticklabels([str(k) for k in intervals])
        ax.set_xlabel("network update interval (steps)")
        ax.grid(alpha=0.3)
        ax.legend()
    ax_t.set_ylabel("wall time per run (s)")
    ax_r.set_ylabel("final cumulative pseudo-regret")
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "bandit_fig3.png"), dpi=120)
    plt.close(fig)
    if rows:
        lines.append(f"### Fig. 3 sweep ({rows[0][2]['seeds']} seeds per point)\n")
        lines.append("| algo | K | final mean ± std | wall s/run |")
        lines.append("|---|---|---|---|")
        for algo, k, s in rows:
            lines.append(f"| {algo} | {k} | {s['final_mean']:.1f} ± {s['final_std']:.1f} | "
                         f"{s['wall_seconds_mean']:.2f} |")
        lines.append("")


def fig4(results, figures, lines):
    base = os.path.join(results, "fig4")
    if not os.path.isdir(base):
        return
    sweeps = [("blr_m", [1, 5, 10, 25, 50], "posterior update interval M (steps)"),
              ("lambda_", [0.01, 0.03, 0.1, 0.3, 1, 3], "IDS lambda")]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, (prefix, values, label) in zip(axes, sweeps):
        xs, ys, sd = [], [], []
        for v in values:
            s = load_summary(os.path.join(base, f"{prefix}{v}"))
            if s is None:
                continue
            xs.append(v)
            ys.append(s["final_mean"])
            sd.append(s["final_std"])
            lines.append(f"- BNL-IDS, {label} = {v}: {s['final_mean']:.1f} ± {s['final_std']:.1f} "
                         f"({s['seeds']} seeds, collapsed {s['collapsed_runs']})")
        if xs:
            ax.errorbar(xs, ys, yerr=sd, marker="o", capsize=3)
        ax.set_xscale("log")
        ax.set_xlabel(label)
        ax.set_ylabel("BNL-IDS final cumulative pseudo-regret")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "bandit_fig4.png"), dpi=120)
    plt.close(fig)
    lines.append("")


def load_per_seed(folder):
    """Per-seed cumulative pseudo-regret columns of regret_per_seed.csv ({} if it is missing)."""
    path = os.path.join(folder, "regret_per_seed.csv")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    seeds = [k for k in rows[0] if k.startswith("seed_")]
    return {k[len("seed_"):]: [float(r[k]) for r in rows] for k in seeds}


def single_run(folder):
    """The regret plot of one bnl-bench bandit run folder; returns the PNG's path."""
    summary = load_summary(folder)
    steps, mean, std = load_regret(folder)
    if not steps:
        sys.exit(f"plot_bandit.py: {os.path.join(folder, 'regret.csv')} has no rows")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    line, = ax.plot(steps, mean, label=f"{summary['algo']}: mean ± std")
    ax.fill_between(steps, [m - s for m, s in zip(mean, std)], [m + s for m, s in zip(mean, std)],
                    alpha=0.2, color=line.get_color())
    per_seed = load_per_seed(folder)
    for i, (seed, values) in enumerate(per_seed.items()):
        ax.plot(steps[:len(values)], values, color=line.get_color(), lw=0.6, alpha=0.4,
                label="one seed each" if i == 0 else None)
    ax.set_xlabel("step")
    ax.set_ylabel("cumulative pseudo-regret")
    ax.set_title(f"Mushroom bandit, {summary['algo']}: {summary['seeds']} seeds, "
                 f"{summary['steps']} steps (final {summary['final_mean']:.1f} ± "
                 f"{summary['final_std']:.1f})")
    ax.legend(loc="upper left")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    os.makedirs(os.path.join(folder, "plots"), exist_ok=True)
    out = os.path.join(folder, "plots", "regret.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", help="a bnl-bench bandit run folder, or a folder written by "
                        "run_bandit_comparison.sh")
    parser.add_argument("--figures", default=None, help="where PNGs go (default: RESULTS)")
    args = parser.parse_args()
    if not os.path.isdir(args.results):
        sys.exit(f"plot_bandit.py: no results folder '{args.results}'")
    if os.path.exists(os.path.join(args.results, "summary.json")) and \
            os.path.exists(os.path.join(args.results, "regret.csv")):
        print(single_run(args.results))
        return
    if not any(os.path.isdir(os.path.join(args.results, d)) for d in ("main", "fig3", "fig4")):
        sys.exit(f"plot_bandit.py: '{args.results}' holds no bandit results (no summary.json and "
                 "regret.csv, and no main/, fig3/ or fig4/)")
    figures = args.figures or args.results
    os.makedirs(figures, exist_ok=True)
    lines = []
    fig2(args.results, figures, lines)
    fig3(args.results, figures, lines)
    if os.path.isdir(os.path.join(args.results, "fig4")):
        lines.append("### Fig. 4 sweeps (BNL-IDS)\n")
    fig4(args.results, figures, lines)
    report = "\n".join(lines)
    with open(os.path.join(args.results, "summary.md"), "w") as f:
        f.write(report + "\n")
    print(report)


if __name__ == "__main__":
    main()
