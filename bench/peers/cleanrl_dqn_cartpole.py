#!/usr/bin/python3
"""The PyTorch peer of `bnl-bench mdp --algo dqn` on CartPole-v1 (issue 23).

A plain DQN in the shape of CleanRL's dqn.py: a 4 -> 64 -> 64 -> 2 ReLU MLP, a replay buffer of
numpy arrays sampled uniformly, batch 32, one Adam step per environment step after
`--learning-starts` transitions, a target network copied every `--target-interval` steps, a
TD target r + gamma (1 - terminated) max_a Q_target(x', a) with the mean squared error, and
epsilon-greedy actions (epsilon 1 -> 0.05, linearly over the first 10 % of the run). The
schedule is the one `bnl-bench mdp` uses (1000 learning starts, target sync every 500 steps),
so both train 9000 minibatches in 10 000 steps. The environment is bench/python/pure_cartpole.py
(Gymnasium's dynamics), since Gymnasium is not installed.

Runs on one thread (torch.set_num_threads(1)) and prints one JSON line: the CPU seconds of the
training loop (time.process_time() around it, so the torch import and the setup are excluded),
the steps, train steps and episodes, and the mean return of the last 10 training episodes (a
check that it learns, not a benchmark figure).

Needs Debian's python3-torch (a benchmark-only dependency, not in tools/install_deps.sh).
"""

import argparse
import json
import os
import random
import sys
import time

import numpy as np
import torch
from torch import nn

# The one pure-Python CartPole of the project (also the baseline of bench/python/).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from pure_cartpole import PureCartPole  # noqa: E402

OBS_DIM = 4
NUM_ACTIONS = 2


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--steps", type=int, default=10000, help="environment steps (default 10000)")
    p.add_argument("--seed", type=int, default=0, help="seed of numpy, torch and the env")
    p.add_argument("--batch-size", type=int, default=32)
    p.add_argument("--learning-starts", type=int, default=1000,
                   help="transitions before the first train step (default 1000)")
    p.add_argument("--target-interval", type=int, default=500,
                   help="steps between target-network copies (default 500)")
    p.add_argument("--buffer-size", type=int, default=50000)
    p.add_argument("--lr", type=float, default=2e-3, help="Adam learning rate (default 2e-3)")
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--hidden", type=int, default=64, help="width of both hidden layers")
    args = p.parse_args(argv)
    if args.steps <= 0 or args.batch_size <= 0 or args.learning_starts <= 0:
        p.error("--steps, --batch-size and --learning-starts must be > 0")
    return args


class QNetwork(nn.Module):
    def __init__(self, hidden):
        super().__init__()
        self.network = nn.Sequential(
            nn.Linear(OBS_DIM, hidden), nn.ReLU(),
            nn.Linear(hidden, hidden), nn.ReLU(),
            nn.Linear(hidden, NUM_ACTIONS))

    def forward(self, x):
        return self.network(x)


class ReplayBuffer:
    """Transitions in preallocated numpy arrays, overwritten oldest first."""

    def __init__(self, capacity, rng):
        self.obs = np.zeros((capacity, OBS_DIM), dtype=np.float32)
        self.next_obs = np.zeros((capacity, OBS_DIM), dtype=np.float32)
        self.actions = np.zeros((capacity, 1), dtype=np.int64)
        self.rewards = np.zeros(capacity, dtype=np.float32)
        self.dones = np.zeros(capacity, dtype=np.float32)
        self.capacity = capacity
        self.size = 0
        self.head = 0
        self.rng = rng

    def add(self, obs, next_obs, action, reward, terminated):
        i = self.head
        self.obs[i] = obs
        self.next_obs[i] = next_obs
        self.actions[i, 0] = action
        self.rewards[i] = reward
        self.dones[i] = float(terminated)
        self.head = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, batch):
        idx = self.rng.integers(0, self.size, size=batch)
        return (torch.from_numpy(self.obs[idx]), torch.from_numpy(self.next_obs[idx]),
                torch.from_numpy(self.actions[idx]), torch.from_numpy(self.rewards[idx]),
                torch.from_numpy(self.dones[idx]))


def epsilon_at(step, total):
    """1 -> 0.05 linearly over the first 10 % of the run, then 0.05."""
    duration = 0.1 * total
    return max(0.05, 1.0 + (0.05 - 1.0) * step / duration)


def train(args):
    torch.set_num_threads(1)
    torch.set_num_interop_threads(1)
    random.seed(args.seed)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    env = PureCartPole()
    q = QNetwork(args.hidden)
    target = QNetwork(args.hidden)
    target.load_state_dict(q.state_dict())
    optimizer = torch.optim.Adam(q.parameters(), lr=args.lr)
    buffer = ReplayBuffer(args.buffer_size, rng)
    returns = []
    episode_return = 0.0
    train_steps = 0

    started = time.process_time()
    obs = np.array(env.reset(seed=args.seed)[0], dtype=np.float32)
    for step in range(1, args.steps + 1):
        if random.random() < epsilon_at(step, args.steps):
            action = random.randrange(NUM_ACTIONS)
        else:
            with torch.no_grad():
                action = int(q(torch.from_numpy(obs)).argmax().item())
        next_list, reward, terminated, truncated, _ = env.step(action)
        next_obs = np.array(next_list, dtype=np.float32)
        buffer.add(obs, next_obs, action, reward, terminated)
        episode_return += reward
        if terminated or truncated:
            returns.append(episode_return)
            episode_return = 0.0
            obs = np.array(env.reset()[0], dtype=np.float32)
        else:
            obs = next_obs
        if step > args.learning_starts:
            b_obs, b_next, b_actions, b_rewards, b_dones = buffer.sample(args.batch_size)
            with torch.no_grad():
                target_max = target(b_next).max(dim=1).values
                td_target = b_rewards + args.gamma * target_max * (1.0 - b_dones)
            predicted = q(b_obs).gather(1, b_actions).squeeze(1)
            loss = nn.functional.mse_loss(predicted, td_target)
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
            train_steps += 1
        if step % args.target_interval == 0:
            target.load_state_dict(q.state_dict())
    cpu_seconds = time.process_time() - started

    last = returns[-10:]
    return {"peer": "cleanrl-dqn-pytorch", "torch": torch.__version__,
            "threads": torch.get_num_threads(), "steps": args.steps,
            "train_steps": train_steps, "episodes": len(returns),
            "cpu_seconds": cpu_seconds, "steps_per_cpu_second": args.steps / cpu_seconds,
            "last10_mean_return": sum(last) / len(last) if last else float("nan")}


def main(argv):
    print(json.dumps(train(parse_args(argv))))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
