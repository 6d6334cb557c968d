#!/usr/bin/env python3
"""Plots a `bnl-bench mdp` result folder: greedy evaluation return against environment steps and
against training wall time (mean +- std over seeds, thin lines per seed), and, where the folder
has an exploration.csv, what the exploration did per evaluation interval.

Usage: /usr/bin/python3 tools/plot_mdp.py RUN_DIR [RUN_DIR ...] [--out FILE]
With one folder the plots go to RUN_DIR/plots/returns.png and RUN_DIR/plots/exploration.png; with
several (e.g. one per algorithm on the same env) they share the axes and --out names the returns
file (default: returns.png; the exploration plot goes beside it as exploration.png)."""
import argparse
import os
import sys

from bench_run_folder import load_run
import plot_exploration

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_mdp.py: matplotlib is missing; install python3-matplotlib and use /usr/bin/python3")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="+")
    p.add_argument("--out")
    a = p.parse_args()
    loaded = [load_run(r, "plot_mdp.py") for r in a.runs]
    fig, (ax_steps, ax_time) = plt.subplots(1, 2, figsize=(11, 4))
    for s, d in loaded:
        label = f"{s['algo']} ({s['seeds']} seed{'s' if s['seeds'] != 1 else ''})"
        lo = [m - e for m, e in zip(d["mean"], d["std"])]
        hi = [m + e for m, e in zip(d["mean"], d["std"])]
        line, = ax_steps.plot(d["step"], d["mean"], label=label)
        ax_steps.fill_between(d["step"], lo, hi, alpha=0.2, color=line.get_color())
        ax_time.plot(d["seconds"], d["mean"], color=line.get_color(), label=label)
        ax_time.fill_between(d["seconds"], lo, hi, alpha=0.2, color=line.get_color())
        if len(loaded) == 1:
            for y in d["per_seed"]:
                ax_steps.plot(d["step"], y, color=line.get_color(), lw=0.6, alpha=0.5)
    s0 = loaded[0][0]
    noise = " with reward noise" if s0.get("config", {}).get("reward_noise") else ""
    seeds = s0["seeds"]
    spread = "mean ± std over seeds" if seeds != 1 else "one seed"
    fig.suptitle(f"{s0['env']}{noise}: greedy evaluation return ({spread})")
    threshold = s0.get("reward_threshold")
    for ax in (ax_steps, ax_time):
        if threshold is not None:
            ax.axhline(threshold, color="grey", ls="--", lw=0.8, label="solved threshold")
        ax.set_ylabel("evaluation return")
        ax.grid(alpha=0.3)
    ax_steps.set_xlabel("environment steps")
    ax_time.set_xlabel("training wall time [s]")
    ax_steps.legend(loc="lower right", fontsize=8)
    if a.out:
        out = a.out
    elif len(a.runs) == 1:
        os.makedirs(os.path.join(a.runs[0], "plots"), exist_ok=True)
        out = os.path.join(a.runs[0], "plots", "returns.png")
    else:
        out = "returns.png"
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)
    # What the exploration did, where the runs wrote exploration.csv (tools/plot_exploration.py).
    runs = [(s["algo"], plot_exploration.load(os.path.join(r, "exploration.csv"))[1])
            for (s, _), r in zip(loaded, a.runs)
            if os.path.exists(os.path.join(r, "exploration.csv"))]
    if runs:
        title = f"{s0['env']}: exploration per evaluation interval ({spread})"
        done = plot_exploration.plot(
            runs, title, os.path.join(os.path.dirname(out) or ".", "exploration.png"))
        if done:
            print(done)


if __name__ == "__main__":
    main()
