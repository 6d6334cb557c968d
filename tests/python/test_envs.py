"""bnl_swarm.make: Gymnasium's API shape for every env of docs/envs.md, errors, determinism,
reward noise and get_state / set_state."""

import math
import unittest

import numpy as np

import support  # noqa: F401  (paths)
import bnl_swarm


class ApiShapeTest(unittest.TestCase):
    def test_every_env_has_gymnasiums_shape(self):
        for name in bnl_swarm.ENV_IDS:
            with self.subTest(env=name):
                env = bnl_swarm.make(name)
                obs, info = env.reset(seed=3)
                self.assertIsInstance(info, dict)
                self.assertEqual(obs.dtype, np.float32)
                self.assertEqual(obs.shape, env.observation_space.shape)
                self.assertEqual(env.observation_space.dtype, np.float32)
                if env.discrete:
                    self.assertEqual(env.action_space.n, env.action_count)
                    action = env.action_space.n - 1
                else:
                    space = env.action_space
                    self.assertEqual(space.shape, (env.action_count,))
                    self.assertTrue(np.all(space.low < space.high))
                    action = np.zeros(space.shape)
                result = env.step(action)
                self.assertEqual(len(result), 5)
                obs, reward, terminated, truncated, info = result
                self.assertEqual(obs.shape, env.observation_space.shape)
                self.assertIsInstance(reward, float)
                self.assertIsInstance(terminated, bool)
                self.assertIsInstance(truncated, bool)
                self.assertIsInstance(info, dict)

    def test_cartpole_spaces(self):
        env = bnl_swarm.make("CartPole-v1")
        self.assertEqual(env.observation_space.shape, (4,))
        self.assertEqual(env.action_space.n, 2)
        self.assertEqual(env.state_fields, ["x", "x_dot", "theta", "theta_dot"])
        pendulum = bnl_swarm.make("Pendulum-v1")
        self.assertEqual(pendulum.action_space.shape, (1,))
        self.assertEqual(float(pendulum.action_space.low[0]), -2.0)
        self.assertEqual(float(pendulum.action_space.high[0]), 2.0)

    def test_cartpole_time_limit(self):
        env = bnl_swarm.make("CartPole-v1")
        env.reset(seed=0)
        env.set_state([0.0, 0.0, 0.0, 0.0], steps=499)
        _, _, terminated, truncated, _ = env.step(1)
        self.assertFalse(terminated)
        self.assertTrue(truncated)


class ErrorTest(unittest.TestCase):
    def test_unknown_env_names_the_known_ones(self):
        with self.assertRaisesRegex(ValueError, "unknown environment 'CartPole-v9'.*CartPole-v1"):
            bnl_swarm.make("CartPole-v9")

    def test_discrete_action_out_of_range(self):
        env = bnl_swarm.make("CartPole-v1")
        env.reset(seed=0)
        with self.assertRaisesRegex(ValueError, r"must be in \[0, 2\), got 2"):
            env.step(2)
        with self.assertRaisesRegex(ValueError, "must be an integer"):
            env.step(0.5)
        with self.assertRaisesRegex(ValueError, "must be an integer"):
            env.step([0, 1])
        # numpy integers are integers.
        env.step(np.int64(1))

    def test_continuous_action_shape(self):
        env = bnl_swarm.make("HalfCheetah-v4")
        env.reset(seed=0)
        with self.assertRaisesRegex(ValueError, r"must have shape \(6,\), got shape \(5,\)"):
            env.step(np.zeros(5))
        with self.assertRaisesRegex(ValueError, r"must have shape \(6,\), got shape \(2, 3\)"):
            env.step(np.zeros((2, 3)))
        with self.assertRaisesRegex(ValueError, "must be finite"):
            env.step([0, 0, 0, float("nan"), 0, 0])
        with self.assertRaisesRegex(ValueError, "must be numbers"):
            env.step("left")

    def test_bad_state(self):
        env = bnl_swarm.make("CartPole-v1")
        with self.assertRaisesRegex(ValueError, r"the state must have shape \(4,\)"):
            env.set_state([0.0, 0.0])
        with self.assertRaisesRegex(ValueError, "steps must be >= 0"):
            env.set_state([0.0] * 4, steps=-1)


class DeterminismTest(unittest.TestCase):
    def rollout(self, name, seed, steps=50):
        env = bnl_swarm.make(name)
        obs, _ = env.reset(seed=seed)
        out = [obs]
        rng = np.random.default_rng(seed)
        for _ in range(steps):
            if env.discrete:
                action = int(rng.integers(env.action_count))
            else:
                action = rng.uniform(env.action_low, env.action_high, env.action_count)
            obs, reward, terminated, truncated, _ = env.step(action)
            out.append(np.append(obs, reward))
            if terminated or truncated:
                obs, _ = env.reset()
                out.append(obs)
        return out

    def test_same_seed_same_episode(self):
        for name in ("CartPole-v1", "Acrobot-v1", "Pendulum-v1", "DoorKey-5x5"):
            with self.subTest(env=name):
                a, b = self.rollout(name, 11), self.rollout(name, 11)
                self.assertTrue(all(np.array_equal(x, y) for x, y in zip(a, b)))
                c = self.rollout(name, 12)
                self.assertFalse(np.array_equal(a[0], c[0]))

    def test_reset_without_seed_continues_the_stream(self):
        env = bnl_swarm.make("CartPole-v1")
        first, _ = env.reset(seed=5)
        second, _ = env.reset()
        self.assertFalse(np.array_equal(first, second))
        again, _ = env.reset(seed=5)
        self.assertTrue(np.array_equal(first, again))


class RewardNoiseTest(unittest.TestCase):
    def test_noise_is_seeded_and_heteroscedastic(self):
        # CartPole earns r = 1 per step, so eps ~ N(0, 0.1): over 4000 draws the sample mean is
        # within 5 standard errors (5 sqrt(0.1 / 4000) = 0.025) of 0 and the sample variance
        # within 5 of its standard errors (5 * 0.1 sqrt(2 / 3999) = 0.011) of 0.1.
        env = bnl_swarm.make("CartPole-v1", reward_noise=True)
        self.assertTrue(env.reward_noise)
        eps = []
        env.reset(seed=1)
        while len(eps) < 4000:
            _, reward, terminated, truncated, info = env.step(len(eps) % 2)
            self.assertEqual(info["raw_reward"], 1.0)
            eps.append(reward - info["raw_reward"])
            if terminated or truncated:
                env.reset()
        eps = np.array(eps)
        self.assertLess(abs(eps.mean()), 0.025)
        self.assertLess(abs(eps.var(ddof=1) - 0.1), 0.011)
        # The same seed gives the same noise.
        again = bnl_swarm.make("CartPole-v1", reward_noise=True)
        again.reset(seed=1)
        self.assertEqual(again.step(0)[1] - 1.0, eps[0])

    def test_zero_reward_stays_zero(self):
        # DoorKey pays 0 until the goal, and 0 + N(0, 0.1 * 0) is exactly 0.
        env = bnl_swarm.make("DoorKey-5x5", reward_noise=True)
        env.reset(seed=0)
        self.assertEqual(env.step(0)[1], 0.0)


class StateTest(unittest.TestCase):
    def test_get_state_set_state_replays_bit_for_bit(self):
        for name in ("CartPole-v1", "Acrobot-v1", "MountainCar-v0", "Pendulum-v1",
                     "MountainCarContinuous-v0", "DoorKey-8x8"):
            with self.subTest(env=name):
                env = bnl_swarm.make(name)
                env.reset(seed=2)
                rng = np.random.default_rng(0)
                actions = [int(rng.integers(env.action_count)) if env.discrete
                           else rng.uniform(-1, 1, env.action_count) for _ in range(30)]
                for a in actions[:10]:
                    env.step(a)
                state, steps = env.get_state()
                self.assertEqual(len(state), len(env.state_fields))
                first = [env.step(a)[:4] for a in actions[10:]]
                env.set_state(state, steps)
                second = [env.step(a)[:4] for a in actions[10:]]
                for x, y in zip(first, second):
                    self.assertTrue(np.array_equal(x[0], y[0]))
                    self.assertEqual(x[1:], y[1:])


if __name__ == "__main__":
    unittest.main()
