#!/usr/bin/env python3
"""Speed of the Python package against pure Python, in one run (docs/benchmarks.md, "Python").

  1. one CartPole-v1 step from Python: bnl_swarm.make vs pure_cartpole.py (the same spec in pure
     Python) [us per step];
  2. make_vec("CartPole-v1", 1024): env-steps per second, vs 1024 pure-Python CartPoles stepped
     in a Python loop;
  3. the formation env from Python (actions None: the consensus policy; and random action
     indices) in robot-steps per second, vs `swarm run --transport inproc` on the same config
     (its episode loop's time from logs/episode_times.csv; it also writes the result files).

Rounds interleave the contenders; the figures are medians over the rounds. Usage:
    PYTHONPATH=build/python python3 bench/python/bench_python.py [--rounds 5] [--quick]
"""

import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bnl_swarm  # noqa: E402
from pure_cartpole import PureCartPole  # noqa: E402


def time_single(make_env, steps):
    env = make_env()
    env.reset(seed=0)
    actions = [i % 2 for i in range(steps)]
    step = env.step
    reset = env.reset
    start = time.perf_counter()
    for a in actions:
        _, _, terminated, truncated, _ = step(a)
        if terminated or truncated:
            reset()
    return (time.perf_counter() - start) / steps * 1e6


def time_vec(n, calls):
    vec = bnl_swarm.make_vec("CartPole-v1", n)
    vec.reset(seed=0)
    actions = [np.random.default_rng(i).integers(0, 2, n) for i in range(16)]
    start = time.perf_counter()
    for i in range(calls):
        vec.step(actions[i % 16])
    return n * calls / (time.perf_counter() - start)


def time_pure_vec(n, calls):
    envs = [PureCartPole() for _ in range(n)]
    for e in envs:
        e.reset(seed=0)
    start = time.perf_counter()
    for i in range(calls):
        for k, e in enumerate(envs):
            _, _, terminated, truncated, _ = e.step((i + k) % 2)
            if terminated or truncated:
                e.reset()
    return n * calls / (time.perf_counter() - start)


def time_formation(config, episodes, random_actions):
    env = bnl_swarm.FormationEnv(config)
    rng = np.random.default_rng(0)
    robot_steps = 0
    start = time.perf_counter()
    for episode in range(episodes):
        env.reset(seed=1) if episode == 0 else env.reset()
        while env.agents:
            if random_actions:
                actions = {a: int(rng.integers(env.num_actions)) for a in env.agents}
            else:
                actions = None
            env.step(actions)
            robot_steps += env.num_robots
    return robot_steps / (time.perf_counter() - start)


def time_inproc(config, episodes, folder):
    subprocess.run([str(bnl_swarm.swarm_program()), "run", str(config), "--transport", "inproc",
                    "--out", str(folder), "--episodes", str(episodes), "--seed", "1", "--force",
                    "--progress", "off"], check=True, capture_output=True)
    run = bnl_swarm.load_run(folder)
    with open(Path(folder) / "logs" / "episode_times.csv", newline="") as f:
        seconds = float(list(csv.DictReader(f))[-1]["wall_seconds"])
    robots = len(set(run.trajectories["robot_id"][run.trajectories["kind"] == "robot"]))
    return int(run.episodes["ticks"].sum()) * robots / seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--quick", action="store_true", help="small budgets (a smoke run)")
    parser.add_argument("--config", default="configs/scenarios/formation_spread.yaml")
    args = parser.parse_args()
    steps = 20_000 if args.quick else 200_000
    calls = 200 if args.quick else 2_000
    pure_calls = 2 if args.quick else 20
    episodes = 1 if args.quick else 5
    config = bnl_swarm.data_path(args.config)

    results = {k: [] for k in ("pure_step", "bnl_step", "vec", "pure_vec", "formation_none",
                               "formation_random", "inproc")}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.rounds):
            results["pure_step"].append(time_single(PureCartPole, steps))
            results["bnl_step"].append(time_single(lambda: bnl_swarm.make("CartPole-v1"), steps))
            results["vec"].append(time_vec(1024, calls))
            results["pure_vec"].append(time_pure_vec(1024, pure_calls))
            results["inproc"].append(time_inproc(config, episodes, os.path.join(tmp, f"r{r}")))
            results["formation_none"].append(time_formation(config, episodes, False))
            results["formation_random"].append(time_formation(config, episodes, True))
            print(f"round {r + 1}/{args.rounds} done", file=sys.stderr)
    med = {k: statistics.median(v) for k, v in results.items()}
    spread = {k: (min(v), max(v)) for k, v in results.items()}

    def row(what, key, unit, fmt):
        lo, hi = spread[key]
        return f"| {what} | {fmt.format(med[key])} {unit} | {fmt.format(lo)} - {fmt.format(hi)} |"

    print(f"medians over {args.rounds} interleaved rounds ({steps} single steps, {calls} x 1024 "
          f"vector steps, {episodes} formation episodes of {Path(config).name} per round)\n")
    print("| what | median | range |")
    print("|---|---|---|")
    print(row("CartPole-v1 step, pure Python (baseline)", "pure_step", "us", "{:.2f}"))
    print(row("CartPole-v1 step, bnl_swarm.make", "bnl_step", "us", "{:.2f}"))
    print(row("1024 pure-Python CartPoles in a Python loop", "pure_vec", "env-steps/s", "{:,.0f}"))
    print(row("make_vec(\"CartPole-v1\", 1024)", "vec", "env-steps/s", "{:,.0f}"))
    print(row("formation, swarm run --transport inproc", "inproc", "robot-steps/s", "{:,.0f}"))
    print(row("formation, FormationEnv.step(None)", "formation_none", "robot-steps/s", "{:,.0f}"))
    print(row("formation, FormationEnv.step(random indices)", "formation_random",
              "robot-steps/s", "{:,.0f}"))
    print(f"\nbnl_swarm step / pure Python step: {med['bnl_step'] / med['pure_step']:.3f}; "
          f"make_vec / pure-Python loop: {med['vec'] / med['pure_vec']:.0f}x; "
          f"FormationEnv(None) / inproc: {med['formation_none'] / med['inproc']:.2f}")


if __name__ == "__main__":
    main()
