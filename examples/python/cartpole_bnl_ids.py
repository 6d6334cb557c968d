#!/usr/bin/env python3
"""BNL-IDS (paper §V-B) trained on CartPole-v1 from Python, then evaluated greedily.

The agent (bnl_swarm.MdpAgent) is the C++ one `bnl-bench mdp` runs; this script is only the
environment loop. The default budget (20 000 steps) takes seconds to a minute, depending on
the machine's load; the evaluation loads the saved policy (bnl_swarm.MdpPolicy) and plays it without exploration.

    PYTHONPATH=build/python python3 examples/python/cartpole_bnl_ids.py --steps 20000
"""

import argparse
import os
import tempfile

import bnl_swarm


def evaluate(policy, episodes, seed):
    env = bnl_swarm.make("CartPole-v1")
    returns = []
    for episode in range(episodes):
        obs, _ = env.reset(seed=seed + episode)
        total, done = 0.0, False
        while not done:
            obs, reward, terminated, truncated, _ = env.step(policy.act(obs))
            total += reward
            done = terminated or truncated
        returns.append(total)
    return returns


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000, help="training environment steps")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--eval-episodes", type=int, default=10)
    parser.add_argument("--save", default=None, help="where to write the policy checkpoint")
    args = parser.parse_args()

    env = bnl_swarm.make("CartPole-v1")
    agent = bnl_swarm.MdpAgent("bnl-ids", 4, 2, bnl_swarm.Rng(args.seed), hidden_sizes=[64, 64],
                               learning_starts=min(1000, args.steps // 4),
                               target_update_interval=500)
    rng = bnl_swarm.Rng(args.seed + 1)
    obs, _ = env.reset(seed=args.seed)
    agent.start_episode(rng)
    episode_return, returns = 0.0, []
    for _ in range(args.steps):
        action = agent.act(obs, rng)
        next_obs, reward, terminated, truncated, _ = env.step(action)
        agent.observe(obs, action, reward, next_obs, terminated, rng)
        obs = next_obs
        episode_return += reward
        if terminated or truncated:
            agent.end_episode()
            returns.append(episode_return)
            if len(returns) % 20 == 0:
                recent = returns[-20:]
                print(f"step {agent.steps}: episode {len(returns)}, mean return of the last 20 "
                      f"{sum(recent) / len(recent):.1f}, model version {agent.version}")
            episode_return = 0.0
            obs, _ = env.reset()
            agent.start_episode(rng)

    with tempfile.TemporaryDirectory() as tmp:
        path = args.save or os.path.join(tmp, "cartpole_bnl_ids.ckpt")
        agent.save(path, task="CartPole-v1")
        policy = bnl_swarm.MdpPolicy(path)
        result = evaluate(policy, args.eval_episodes, seed=10_000 + args.seed)
    print(f"trained {agent.steps} steps ({len(returns)} episodes, {agent.train_steps} train "
          f"steps); greedy evaluation over {len(result)} episodes: mean return "
          f"{sum(result) / len(result):.1f} (solved at 475)")


if __name__ == "__main__":
    main()
