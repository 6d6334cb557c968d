"""make_vec("CartPole-v1", n): the same dynamics as n single envs, autoreset, errors."""

import unittest

import numpy as np

import support  # noqa: F401
import bnl_swarm


class VectorEnvTest(unittest.TestCase):
    def test_shapes(self):
        vec = bnl_swarm.make_vec("CartPole-v1", 8)
        obs, info = vec.reset(seed=0)
        self.assertEqual(obs.shape, (8, 4))
        self.assertEqual(obs.dtype, np.float32)
        self.assertEqual(vec.single_action_space.n, 2)
        self.assertEqual(vec.action_space.shape, (8,))
        obs, rewards, terminated, truncated, info = vec.step(np.zeros(8, dtype=np.int64))
        self.assertEqual(rewards.shape, (8,))
        self.assertEqual(terminated.dtype, np.bool_)
        self.assertEqual(truncated.shape, (8,))
        self.assertEqual(info["final_observation"].shape, (8, 4))

    def test_steps_as_single_envs_do(self):
        n = 16
        vec = bnl_swarm.make_vec("CartPole-v1", n)
        vec.reset(seed=3)
        start, steps = vec.get_state()
        singles = []
        for i in range(n):
            env = bnl_swarm.make("CartPole-v1")
            env.set_state(start[i], int(steps[i]))
            singles.append(env)
        rng = np.random.default_rng(1)
        for _ in range(8):
            actions = rng.integers(0, 2, n)
            obs, rewards, terminated, truncated, _ = vec.step(actions)
            states, _ = vec.get_state()
            for i, env in enumerate(singles):
                o, r, te, tr, _ = env.step(int(actions[i]))
                self.assertTrue(np.array_equal(obs[i], o))
                self.assertEqual((rewards[i], terminated[i], truncated[i]), (r, te, tr))
                self.assertTrue(np.array_equal(states[i], env.get_state()[0]))

    def test_autoreset_keeps_the_final_observation(self):
        vec = bnl_swarm.make_vec("CartPole-v1", 2)
        vec.reset(seed=0)
        # Copy 0 one step from the right threshold, copy 1 upright.
        vec.set_state([[2.4, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]], [0, 0])
        obs, _, terminated, truncated, info = vec.step(np.array([1, 0]))
        self.assertEqual(terminated.tolist(), [True, False])
        self.assertEqual(info["_final_observation"].tolist(), [True, False])
        self.assertGreater(info["final_observation"][0][0], 2.4)
        # The new episode starts inside the reset box.
        self.assertTrue(np.all(np.abs(obs[0]) <= 0.05))
        states, steps = vec.get_state()
        self.assertEqual(steps.tolist(), [0, 1])

    def test_copies_do_not_depend_on_n(self):
        small = bnl_swarm.make_vec("CartPole-v1", 4).reset(seed=9)[0]
        large = bnl_swarm.make_vec("CartPole-v1", 64).reset(seed=9)[0]
        self.assertTrue(np.array_equal(small, large[:4]))

    def test_bad_actions_are_value_errors_and_move_nothing(self):
        vec = bnl_swarm.make_vec("CartPole-v1", 4)
        vec.reset(seed=0)
        before = vec.get_state()[0]
        with self.assertRaisesRegex(ValueError, r"shape \(4,\), got shape \(3,\)"):
            vec.step(np.zeros(3, dtype=np.int64))
        with self.assertRaisesRegex(ValueError, "integer array"):
            vec.step(np.zeros(4))
        with self.assertRaisesRegex(ValueError, "action 2 is 5, must be 0 or 1"):
            vec.step(np.array([0, 1, 5, 0]))
        with self.assertRaisesRegex(ValueError, "integer array"):
            vec.step(None)
        self.assertTrue(np.array_equal(before, vec.get_state()[0]))
        with self.assertRaisesRegex(ValueError, "only CartPole-v1"):
            bnl_swarm.make_vec("Acrobot-v1", 2)
        with self.assertRaisesRegex(ValueError, ">= 1"):
            bnl_swarm.make_vec("CartPole-v1", 0)


if __name__ == "__main__":
    unittest.main()
