#!/usr/bin/env python3
"""Scores the candidates of tools/run_mdp_validation.sh and names each method's choice.

Usage: /usr/bin/python3 tools/mdp_validation_report.py DIR [--algos A,B,...]
Reads DIR/<env>/<algo>/<candidate>/summary.json and curves.csv. A candidate's score is the mean,
over the two tasks, of its final greedy return on the validation seeds normalised to [0, 1]
(CartPole-v1: return / 500; DoorKey-5x5: the return itself, at most 1); ties are broken by the
same mean taken over every evaluation along the run (learning speed). Writes DIR/validation.md
(every candidate, best first, per method) and DIR/chosen.json ({algo: candidate}); prints the
choices."""
import argparse
import csv
import json
import os
import statistics
import sys

TASKS = {"CartPole-v1": 500.0, "DoorKey-5x5": 1.0}


def curve_mean(run_dir):
    with open(os.path.join(run_dir, "curves.csv"), newline="") as f:
        return statistics.fmean(float(r["mean"]) for r in csv.DictReader(f))


def load(out, algo):
    """{candidate: {env: (final_mean, curve_mean, per-seed finals)}} for one method."""
    found = {}
    for env in TASKS:
        root = os.path.join(out, env, algo)
        if not os.path.isdir(root):
            continue
        for name in sorted(os.listdir(root)):
            run = os.path.join(root, name)
            path = os.path.join(run, "summary.json")
            if not os.path.exists(path):
                continue
            with open(path) as f:
                s = json.load(f)
            finals = [p["final_return"] for p in s["per_seed"]]
            found.setdefault(name, {})[env] = (s["final_mean"], curve_mean(run), finals)
    return found


def score(runs):
    final = statistics.fmean(runs[e][0] / TASKS[e] for e in TASKS)
    speed = statistics.fmean(runs[e][1] / TASKS[e] for e in TASKS)
    return final, speed


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out")
    p.add_argument("--algos", default="bnl-ids,bnl-ts,dqn,boot-dqn,boot-ids")
    a = p.parse_args()
    lines = ["# Validation (seeds 1000-1001, reward noise): every candidate, best first", ""]
    chosen = {}
    for algo in a.algos.split(","):
        found = {n: r for n, r in load(a.out, algo).items() if all(e in r for e in TASKS)}
        if not found:
            print(f"mdp_validation_report.py: no complete candidate for {algo}", file=sys.stderr)
            return 1
        ranked = sorted(found, key=lambda n: score(found[n]), reverse=True)
        chosen[algo] = ranked[0]
        lines += [f"## {algo}: chosen `{ranked[0]}`", "",
                  "| candidate | score | CartPole final (per seed) | DoorKey final (per seed) "
                  "| mean of evaluations (CartPole / DoorKey) |",
                  "|---|---|---|---|---|"]
        for n in ranked:
            r = found[n]
            final, _ = score(r)
            cells = [" / ".join(f"{v:.3g}" for v in r[e][2]) for e in TASKS]
            lines.append(f"| `{n}` | {final:.3f} | {r['CartPole-v1'][0]:.1f} ({cells[0]}) | "
                         f"{r['DoorKey-5x5'][0]:.3f} ({cells[1]}) | "
                         f"{r['CartPole-v1'][1]:.1f} / {r['DoorKey-5x5'][1]:.3f} |")
        lines.append("")
        print(f"{algo}: {ranked[0]} (score {score(found[ranked[0]])[0]:.3f})")
    with open(os.path.join(a.out, "validation.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(a.out, "chosen.json"), "w") as f:
        json.dump(chosen, f, indent=2)
    print(os.path.join(a.out, "validation.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
