"""A recorded Gymnasium CartPole-v1 episode replays exactly through set_state and step.

The episode is recorded with bench/python/pure_cartpole.py, CartPole-v1 as Gymnasium computes it
(Python floats, math.sin/cos, the spec's order of operations): every observation, reward and
flag of the replay must be equal, bit for bit, and so must the full float64 state."""

import random
import unittest

import numpy as np

import support  # noqa: F401  (puts bench/python on sys.path)
import bnl_swarm
from pure_cartpole import PureCartPole


def record(start, actions):
    env = PureCartPole()
    env.set_state(start)
    rows = []
    for a in actions:
        obs, reward, terminated, truncated, _ = env.step(a)
        rows.append((obs, reward, terminated, truncated, env.state))
    return rows


class GymnasiumReplayTest(unittest.TestCase):
    def test_episode_replays_bit_for_bit(self):
        rng = random.Random(42)
        for episode in range(5):
            start = [rng.uniform(-0.05, 0.05) for _ in range(4)]
            actions = [rng.randrange(2) for _ in range(200)]
            recorded = record(start, actions)
            env = bnl_swarm.make("CartPole-v1")
            env.set_state(start)
            for k, (a, rec) in enumerate(zip(actions, recorded)):
                obs, reward, terminated, truncated, _ = env.step(a)
                where = f"episode {episode}, step {k}"
                self.assertTrue(np.array_equal(obs, np.array(rec[0], dtype=np.float32)), where)
                self.assertEqual((reward, terminated, truncated), rec[1:4], where)
                self.assertEqual(tuple(env.get_state()[0]), rec[4], where)

    def test_replay_continues_past_termination_as_gymnasium(self):
        # Pushing one way ends the episode; a step after it earns 0, as in Gymnasium.
        actions = [1] * 60
        recorded = record([0.0, 0.0, 0.01, 0.0], actions)
        self.assertTrue(any(r[2] for r in recorded))
        env = bnl_swarm.make("CartPole-v1")
        env.set_state([0.0, 0.0, 0.01, 0.0])
        rewards = [env.step(a)[1] for a in actions]
        self.assertEqual(rewards, [r[1] for r in recorded])
        self.assertIn(0.0, rewards)


if __name__ == "__main__":
    unittest.main()
