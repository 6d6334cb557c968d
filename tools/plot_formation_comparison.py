#!/usr/bin/python3
"""The report of the three-method formation comparison (tools/run_formation_comparison.sh, issue 20
item 5; docs/results/formation_comparison.md).

Reads EXP_DIR/train/<algo>_seed<k>/ (episodes.csv, logs/episode_times.csv, exploration.csv,
kept/policy_<n>.ckpt and kept/time_<n>_<t>.txt, the /usr/bin/time -v output of each leg) and
EXP_DIR/eval/<algo>_seed<k>/<scene>/<setting>/ and EXP_DIR/eval/baselines/<scene>/<policy>/
(metrics.json, decisions.csv), and writes into EXP_DIR/report/:
  training_curves.png  success and return per robot (trailing window) against episodes and against
                       training wall time, mean +- std over seeds (tools/plot_formation.py's panels)
  heldout_curve.png    held-out Fig. 7 success (mean over the three scenes, network alone) of the
                       kept checkpoints against training episodes, mean +- std over seeds
  comparison.md        the tables: training cost and speed, held-out success / collisions per scene
                       and setting, per seed, the paired verdicts, the gate's closures
Usage: /usr/bin/python3 tools/plot_formation_comparison.py EXP_DIR --episodes N [--window N]
  --episodes N  the final training episode count (the policies evaluated)
"""
import argparse
import csv
import glob
import json
import os
import re
import statistics
import sys

import plot_formation
from plot_formation import plt

ALGOS = ["bnl-ids", "bnl-ts", "dqn"]
NAMES = {"bnl-ids": "BNL-IDS", "bnl-ts": "BNL-TS", "dqn": "DQN"}
SETTINGS = ["alone", "shield", "gate", "shield_gate"]
SETTING_NAMES = {"alone": "network alone", "shield": "with the shield",
                 "gate": "with the gate", "shield_gate": "with the shield and the gate"}
FIG7 = ["formation_opposite", "formation_side", "formation_spread"]


def parse_time_v(text):
    """{'wall_s', 'cpu_s'} of one /usr/bin/time -v report: the elapsed wall clock ('m:ss.ss' or
    'h:mm:ss') and user + system time."""
    wall = cpu = None
    for line in text.splitlines():
        key, _, value = line.strip().rpartition(": ")
        if key.startswith("Elapsed (wall clock) time"):
            wall = 0.0
            for part in value.split(":"):
                wall = 60.0 * wall + float(part)
        elif key in ("User time (seconds)", "System time (seconds)"):
            cpu = (cpu or 0.0) + float(value)
    if wall is None or cpu is None:
        raise ValueError("not a /usr/bin/time -v report (no elapsed, user or system time)")
    return {"wall_s": wall, "cpu_s": cpu}


def run_cost(run_dir):
    """Wall and CPU seconds of a training run: the sum over its legs' time files."""
    total = {"wall_s": 0.0, "cpu_s": 0.0}
    for path in sorted(glob.glob(os.path.join(run_dir, "kept", "time_*.txt"))):
        try:
            leg = parse_time_v(open(path).read())
        except ValueError as e:
            sys.exit(f"plot_formation_comparison.py: {path}: {e}")
        for key in total:
            total[key] += leg[key]
    return total


def paired_verdict(ids, other, higher_is_better=True):
    """The protocol's rule for one comparison of BNL-IDS against another method, values paired by
    training seed ({seed: value}): 'holds' when BNL-IDS is ahead in the mean over the common seeds
    and on at least 2 of them (of 3), 'contradicted' when the other method is ahead that way,
    'not separated' otherwise. A tie is nobody's lead."""
    seeds = sorted(set(ids) & set(other))
    if not seeds:
        return "-"
    sign = 1.0 if higher_is_better else -1.0
    lead = [sign * (ids[s] - other[s]) for s in seeds]
    need = (2 * len(seeds) + 2) // 3  # 2 of 3
    mean = statistics.fmean(lead)
    if mean > 0 and sum(d > 0 for d in lead) >= need:
        return "holds"
    if mean < 0 and sum(d < 0 for d in lead) >= need:
        return "contradicted"
    return "not separated"


def first_reaching(curve, threshold):
    """First episode (1-based) whose trailing success reaches threshold, or None."""
    return next((e for e, s in zip(curve["episode"], curve["success"]) if s >= threshold), None)


def runs_of(exp):
    """{algo: {seed: train dir}} of EXP_DIR/train/<algo>_seed<k>."""
    runs = {}
    for d in sorted(glob.glob(os.path.join(exp, "train", "*_seed*"))):
        m = re.match(r"(.+)_seed(\d+)$", os.path.basename(d))
        if m and os.path.isfile(os.path.join(d, "episodes.csv")):
            runs.setdefault(m.group(1), {})[int(m.group(2))] = d
    return runs


def metrics(path):
    f = os.path.join(path, "metrics.json")
    return json.load(open(f)) if os.path.isfile(f) else None


def gate_share(run):
    """Share of the learned decisions on which the epistemic gate closed (decisions.csv), or None."""
    path = os.path.join(run, "decisions.csv")
    if not os.path.isfile(path):
        return None
    rows = [r["gate"] for r in csv.DictReader(open(path)) if r.get("gate")]
    return sum(g == "1" for g in rows) / len(rows) if rows else None


def non_greedy_shares(run_dir):
    """Share of decisions off the greedy action in the first and the last exploration.csv window."""
    path = os.path.join(run_dir, "exploration.csv")
    rows = list(csv.DictReader(open(path))) if os.path.isfile(path) else []
    if not rows:
        return None, None
    return float(rows[0]["non_greedy_share"]), float(rows[-1]["non_greedy_share"])


def decision_habits(rows):
    """(non-greedy share, switch share) of decisions.csv rows (dicts): the share of learned
    decisions the exploration rule moved off the greedy action, and the share of a robot's
    decisions on consecutive ticks of one episode that change the action (a policy that holds a
    course switches rarely; uniform random choice among 20 actions switches 95 % of the time)."""
    explored = [r["explored"] == "1" for r in rows if r["explored"] != ""]
    last, switches, pairs = {}, 0, 0
    for r in rows:
        key, tick = (r["episode"], r["robot_id"]), int(r["tick"])
        if key in last and last[key][0] == tick - 1:
            pairs += 1
            switches += last[key][1] != r["action"]
        last[key] = (tick, r["action"])
    return (sum(explored) / len(explored) if explored else None,
            switches / pairs if pairs else None)


def last_episodes_habits(run_dir, episodes):
    """decision_habits of the last `episodes` training episodes in RUN_DIR/decisions.csv."""
    path = os.path.join(run_dir, "decisions.csv")
    if not os.path.isfile(path):
        return None, None
    rows = list(csv.DictReader(open(path)))
    if not rows:
        return None, None
    first = max(int(r["episode"]) for r in rows) - episodes + 1
    return decision_habits([r for r in rows if int(r["episode"]) >= first])


def fmt_mean(values, scale=100.0, digits=0):
    """Percent mean (+- std over training seeds) of the non-null values: plot_formation's rule."""
    return plot_formation.fmt(values, scale=scale, digits=digits)


def scenes_of(exp):
    names = set()
    for d in glob.glob(os.path.join(exp, "eval", "*", "*", "*", "metrics.json")):
        names.add(d.split(os.sep)[-3])
    names.discard("calibration")
    return [s for s in FIG7 if s in names] + sorted(names - set(FIG7))


def training_section(exp, runs, window, episodes):
    curves = {a: [(s, plot_formation.read_training(d, window)) for s, d in sorted(runs[a].items())]
              for a in ALGOS if a in runs}
    out = os.path.join(exp, "report", "training_curves.png")
    plot_formation.draw_training(curves, window, "Formation, Fig. 7 patterns mixed, in process", out)
    lines = [f"| method | seed | episodes | wall [s] | CPU [s] | episode time [s] | "
             f"first 50 % (trailing {window}) | first 80 % | training success, last 100 | "
             "non-greedy decisions, first / last window | last 100 episodes: non-greedy, "
             "action switches |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for algo, seed_curves in curves.items():
        for seed, c in seed_curves:
            d = runs[algo][seed]
            rows = list(csv.DictReader(open(os.path.join(d, "episodes.csv"))))
            last = rows[-100:]
            success = sum(r["end"] == "success" for r in last) / max(1, len(last))
            cost = run_cost(d)
            first, final = non_greedy_shares(d)
            shares = "-" if first is None else f"{100 * first:.0f} / {100 * final:.0f} %"
            seconds = c["seconds"][-1] if c["seconds"] else float("nan")
            hit = [first_reaching(c, t) for t in (0.5, 0.8)]
            habits = " / ".join("-" if h is None else f"{100 * h:.0f} %"
                                for h in last_episodes_habits(d, 100))
            lines.append(f"| {NAMES.get(algo, algo)} | {seed} | {len(rows)} | {cost['wall_s']:.0f} | "
                         f"{cost['cpu_s']:.0f} | {seconds:.0f} | "
                         + " | ".join("-" if h is None else str(h) for h in hit)
                         + f" | {100 * success:.0f} % | {shares} | {habits} |")
    return "\n".join(lines)


def heldout_curve(exp, runs, episodes):
    """{algo: {seed: {episode: mean Fig. 7 success}}} of the kept checkpoints (eval/.../curve/<n>)
    and the final policy (network alone)."""
    out = {}
    for algo in ALGOS:
        for seed in sorted(runs.get(algo, {})):
            base = os.path.join(exp, "eval", f"{algo}_seed{seed}")
            points = {}
            for d in sorted(glob.glob(os.path.join(base, "curve", "*"))):
                ms = [metrics(os.path.join(d, s)) for s in FIG7]
                if all(ms):
                    points[int(os.path.basename(d))] = statistics.fmean(m["success_rate"] for m in ms)
            ms = [metrics(os.path.join(base, s, "alone")) for s in FIG7]
            if all(ms):
                points[episodes] = statistics.fmean(m["success_rate"] for m in ms)
            if points:
                out.setdefault(algo, {})[seed] = points
    return out


def draw_heldout(curve, path):
    fig, ax = plt.subplots(figsize=(6, 4))
    for algo, seeds in curve.items():
        xs = sorted(set.intersection(*[set(p) for p in seeds.values()]))
        ys = [[100 * seeds[s][x] for s in seeds] for x in xs]
        mean = [statistics.fmean(y) for y in ys]
        std = [statistics.pstdev(y) for y in ys]
        line, = ax.plot(xs, mean, marker="o", label=f"{NAMES[algo]} ({len(seeds)} seeds)")
        ax.fill_between(xs, [m - s for m, s in zip(mean, std)], [m + s for m, s in zip(mean, std)],
                        color=line.get_color(), alpha=0.2)
    ax.set_xlabel("training episodes")
    ax.set_ylabel("held-out Fig. 7 success [%] (network alone)")
    ax.set_title("Held-out success of the kept checkpoints (mean ± std over seeds)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def eval_cells(exp, runs, scene, setting, key):
    """{algo: {seed: metrics[key]}} of one scene and setting."""
    out = {}
    for algo in ALGOS:
        for seed in sorted(runs.get(algo, {})):
            m = metrics(os.path.join(exp, "eval", f"{algo}_seed{seed}", scene, setting))
            if m is not None:
                out.setdefault(algo, {})[seed] = m[key]
    return out


def evaluation_section(exp, runs, scenes):
    parts = []
    for setting in SETTINGS:
        lines = [f"**{SETTING_NAMES[setting]}** (success / collisions %, mean ± std over seeds)", "",
                 "| scene | BNL-IDS | BNL-TS | DQN | ORCA | scripted |", "|---|---|---|---|---|---|"]
        rows = 0
        for scene in scenes:
            succ = eval_cells(exp, runs, scene, setting, "success_rate")
            coll = eval_cells(exp, runs, scene, setting, "collision_rate")
            if not succ:
                continue
            rows += 1
            cells = [f"{fmt_mean(succ[a].values())} / {fmt_mean(coll[a].values())}" if a in succ
                     else "-" for a in ALGOS]
            for policy in ("orca", "scripted"):
                m = metrics(os.path.join(exp, "eval", "baselines", scene, policy))
                cells.append("-" if m is None else
                             f"{100 * m['success_rate']:.0f} / {100 * m['collision_rate']:.0f}")
            lines.append(f"| {scene} | " + " | ".join(cells) + " |")
        if rows:
            parts.append("\n".join(lines))
    return "\n\n".join(parts)


def per_seed_section(exp, runs, scenes, setting="alone"):
    seeds = sorted(set().union(*[set(v) for v in runs.values()]))
    head = " | ".join(f"{NAMES[a]} seed {s}" for a in ALGOS if a in runs for s in seeds)
    lines = [f"| scene | {head} |", "|---|" + "---|" * (head.count("|") + 1)]
    for scene in scenes:
        succ = eval_cells(exp, runs, scene, setting, "success_rate")
        cells = [f"{100 * succ[a][s]:.0f}" if s in succ.get(a, {}) else "-"
                 for a in ALGOS if a in runs for s in seeds]
        lines.append(f"| {scene} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def verdict_section(exp, runs, scenes):
    lines = ["| setting | scene | success: BNL-IDS vs DQN | vs BNL-TS | "
             "collisions: BNL-IDS vs DQN | vs BNL-TS |", "|---|---|---|---|---|---|"]
    tally = {}
    for setting in SETTINGS:
        for scene in scenes:
            succ = eval_cells(exp, runs, scene, setting, "success_rate")
            coll = eval_cells(exp, runs, scene, setting, "collision_rate")
            if "bnl-ids" not in succ:
                continue
            cells = []
            for table, higher in ((succ, True), (coll, False)):
                for other in ("dqn", "bnl-ts"):
                    if other not in table:
                        cells.append("-")
                        continue
                    v = paired_verdict(table["bnl-ids"], table[other], higher)
                    diff = 100 * (statistics.fmean(table["bnl-ids"].values())
                                  - statistics.fmean(table[other].values()))
                    cells.append(f"{v} ({diff:+.0f})")
                    kind = "success" if higher else "collisions"
                    tally.setdefault((setting, kind, other), []).append(v)
            lines.append(f"| {SETTING_NAMES[setting]} | {scene} | " + " | ".join(cells) + " |")
    summary = ["| setting | measure | against | holds | not separated | contradicted |",
               "|---|---|---|---|---|---|"]
    for (setting, kind, other), vs in tally.items():
        summary.append(f"| {SETTING_NAMES[setting]} | {kind} | {NAMES[other]} | "
                       f"{vs.count('holds')} | {vs.count('not separated')} | "
                       f"{vs.count('contradicted')} |")
    return "\n".join(summary) + "\n\nPer scene (difference of the means in points):\n\n" + \
        "\n".join(lines)


def gate_section(exp, runs, scenes):
    lines = ["| scene | BNL-IDS gate closed [% of decisions] | BNL-TS |", "|---|---|---|"]
    for scene in scenes:
        cells = []
        for algo in ("bnl-ids", "bnl-ts"):
            shares = [gate_share(os.path.join(exp, "eval", f"{algo}_seed{s}", scene, "gate"))
                      for s in sorted(runs.get(algo, {}))]
            cells.append(fmt_mean(shares, 100.0, 1))
        lines.append(f"| {scene} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("exp_dir")
    p.add_argument("--episodes", type=int, required=True)
    p.add_argument("--window", type=int, default=50)
    a = p.parse_args()
    runs = runs_of(a.exp_dir)
    if not runs:
        sys.exit(f"plot_formation_comparison.py: no training runs under {a.exp_dir}/train")
    os.makedirs(os.path.join(a.exp_dir, "report"), exist_ok=True)
    sections = ["## Training (in process, nice 19)", "",
                training_section(a.exp_dir, runs, a.window, a.episodes)]
    scenes = scenes_of(a.exp_dir)
    curve = heldout_curve(a.exp_dir, runs, a.episodes)
    if curve:
        draw_heldout(curve, os.path.join(a.exp_dir, "report", "heldout_curve.png"))
        sections += ["", "## Held-out Fig. 7 success of the kept checkpoints (network alone, %)", "",
                     "| method | seed | " + " | ".join(
                         str(e) for e in sorted(set().union(*[set(p) for s in curve.values()
                                                             for p in s.values()]))) + " |"]
        xs = sorted(set().union(*[set(p) for s in curve.values() for p in s.values()]))
        sections.append("|---|---|" + "---|" * len(xs))
        for algo, seeds in curve.items():
            for seed, points in seeds.items():
                sections.append(f"| {NAMES[algo]} | {seed} | " + " | ".join(
                    f"{100 * points[x]:.0f}" if x in points else "-" for x in xs) + " |")
    if scenes:
        sections += ["", "## Held-out evaluation", "", evaluation_section(a.exp_dir, runs, scenes),
                     "", "## Per training seed, network alone (success %)", "",
                     per_seed_section(a.exp_dir, runs, scenes),
                     "", "## Paired verdicts (protocol rule)", "",
                     verdict_section(a.exp_dir, runs, scenes),
                     "", "## The epistemic gate", "", gate_section(a.exp_dir, runs, scenes)]
    out = os.path.join(a.exp_dir, "report", "comparison.md")
    with open(out, "w") as f:
        f.write("\n".join(sections) + "\n")
    print(out)


if __name__ == "__main__":
    main()
