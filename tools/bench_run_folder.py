"""Reads one `bnl-bench mdp` or `bnl-bench control` run folder: summary.json and curves.csv (one
row per evaluation: step, mean, std, train_seconds_mean, seed_<k>...). Shared by the plot and
report scripts in tools/."""
import csv
import json
import os
import sys


def load_run(run_dir, tool):
    """(summary dict, curve dict with lists step, mean, std, seconds, per_seed). On a missing or
    malformed folder prints "<tool>: <reason>" and exits with status 2."""
    summary_path = os.path.join(run_dir, "summary.json")
    curves_path = os.path.join(run_dir, "curves.csv")
    if not os.path.isfile(summary_path) or not os.path.isfile(curves_path):
        print(f"{tool}: {run_dir} has no summary.json/curves.csv (not a bnl-bench run folder)",
              file=sys.stderr)
        sys.exit(2)
    try:
        with open(summary_path) as f:
            summary = json.load(f)
        with open(curves_path) as f:
            rows = list(csv.DictReader(f))
        if not rows:
            raise ValueError(f"{curves_path} has no rows")
        seeds = [k for k in rows[0] if k.startswith("seed_")]
        curve = {
            "step": [float(r["step"]) for r in rows],
            "mean": [float(r["mean"]) for r in rows],
            "std": [float(r["std"]) for r in rows],
            "seconds": [float(r["train_seconds_mean"]) for r in rows],
            "per_seed": [[float(r[k]) for r in rows] for k in seeds],
        }
    except (OSError, ValueError, KeyError) as e:
        print(f"{tool}: {run_dir} is malformed: {e}", file=sys.stderr)
        sys.exit(2)
    return summary, curve
