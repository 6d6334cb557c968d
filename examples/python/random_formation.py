#!/usr/bin/env python3
"""A random agent on the formation task (bnl_swarm.FormationEnv, PettingZoo's Parallel API).

Every robot picks a uniformly random correction from the scenario's action set at every tick.
Prints one line per episode and the run's metrics (the fields of metrics.json).

    PYTHONPATH=build/python python3 examples/python/random_formation.py --episodes 3
"""

import argparse

import numpy as np

import bnl_swarm


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="configs/scenarios/formation_spread.yaml",
                        help="run config (found in share/bnl-swarm when not in this folder)")
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--max-ticks", type=int, default=None,
                        help="stop each episode after this many ticks (default: its own end)")
    parser.add_argument("--record", default=None,
                        help="folder for trajectories.csv and episodes.csv")
    args = parser.parse_args()

    env = bnl_swarm.FormationEnv(bnl_swarm.data_path(args.config), record=args.record)
    rng = np.random.default_rng(args.seed)
    for episode in range(args.episodes):
        env.reset(seed=args.seed) if episode == 0 else env.reset()
        returns = dict.fromkeys(env.possible_agents, 0.0)
        ticks = 0
        while env.agents and (args.max_ticks is None or ticks < args.max_ticks):
            actions = {a: int(rng.integers(env.action_space(a).n)) for a in env.agents}
            _, rewards, _, _, _ = env.step(actions)
            for a, r in rewards.items():
                returns[a] += r
            ticks += 1
        end = env.state()["end"]
        mean_return = sum(returns.values()) / len(returns)
        print(f"episode {episode}: {ticks} ticks, end {end}, mean return {mean_return:.3f}")
    print("metrics of the finished episodes:", env.metrics())


if __name__ == "__main__":
    main()
