"""make_vec(name, n): the same dynamics as n single envs, autoreset, errors; CartPole-v1 by its
own batch loop, the other envs by VectorEnv."""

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
        with self.assertRaisesRegex(ValueError, "unknown environment 'Acrobat-v1'"):
            bnl_swarm.make_vec("Acrobat-v1", 2)
        with self.assertRaisesRegex(ValueError, ">= 1"):
            bnl_swarm.make_vec("CartPole-v1", 0)
        with self.assertRaisesRegex(ValueError, ">= 1"):
            bnl_swarm.make_vec("Acrobot-v1", 0)


class GenericVectorEnvTest(unittest.TestCase):
    """VectorEnv: any env of ENV_IDS, stepped as single envs from the same states."""

    def check_steps_as_single_envs_do(self, name, draw_actions, steps=30):
        n = 6
        vec = bnl_swarm.make_vec(name, n)
        self.assertIsInstance(vec, bnl_swarm.VectorEnv)
        obs, _ = vec.reset(seed=5)
        self.assertEqual(obs.shape, (n, vec.obs_dim))
        self.assertEqual(obs.dtype, np.float32)
        start, counts = vec.get_state()
        singles = []
        for i in range(n):
            env = bnl_swarm.make(name)
            env.set_state(start[i], int(counts[i]))
            singles.append(env)
        rng = np.random.default_rng(2)
        for _ in range(steps):
            actions = draw_actions(rng, n)
            obs, rewards, terminated, truncated, info = vec.step(actions)
            for i, env in enumerate(singles):
                o, r, te, tr, _ = env.step(actions[i])
                ended = te or tr
                self.assertEqual(bool(info["_final_observation"][i]), ended)
                self.assertTrue(np.array_equal(info["final_observation"][i], o))
                self.assertEqual((rewards[i], terminated[i], truncated[i]), (r, te, tr))
                if ended:  # the copy restarted; follow it from its new state
                    env.set_state(vec.get_state()[0][i], 0)
                else:
                    self.assertTrue(np.array_equal(obs[i], o))

    def test_discrete(self):
        self.check_steps_as_single_envs_do(
            "Acrobot-v1", lambda rng, n: rng.integers(0, 3, n))
        self.check_steps_as_single_envs_do(
            "DoorKey-5x5", lambda rng, n: rng.integers(0, 7, n))

    def test_continuous(self):
        # Actions outside the box too: the dynamics clip them, as a single env does.
        self.check_steps_as_single_envs_do(
            "Pendulum-v1", lambda rng, n: rng.uniform(-3.0, 3.0, (n, 1)))
        self.check_steps_as_single_envs_do(
            "MountainCarContinuous-v0", lambda rng, n: rng.uniform(-1.5, 1.5, n))

    def test_an_ended_copy_restarts_in_the_same_step(self):
        vec = bnl_swarm.make_vec("Pendulum-v1", 2)
        vec.reset(seed=1)
        states, _ = vec.get_state()
        vec.set_state(states, [199, 0])  # copy 0 one step before Pendulum's 200-step limit
        single = bnl_swarm.make("Pendulum-v1")
        single.set_state(states[0], 199)
        o, r, te, tr, _ = single.step([0.5])
        obs, rewards, terminated, truncated, info = vec.step(np.array([[0.5], [0.5]]))
        self.assertEqual((truncated.tolist(), terminated.tolist()), ([True, False], [False, False]))
        self.assertEqual(info["_final_observation"].tolist(), [True, False])
        self.assertTrue(np.array_equal(info["final_observation"][0], o))
        self.assertEqual(rewards[0], r)
        self.assertEqual(vec.get_state()[1].tolist(), [0, 1])
        self.assertFalse(np.array_equal(obs[0], o))  # the new episode's first observation

    def test_spaces_and_errors(self):
        vec = bnl_swarm.make_vec("Pendulum-v1", 3)
        self.assertEqual(vec.action_space.shape, (3, 1))
        self.assertEqual(vec.single_action_space.shape, (1,))
        vec.reset(seed=0)
        before = vec.get_state()[0]
        with self.assertRaisesRegex(ValueError, "Pendulum-v1 x 3: the actions"):
            vec.step(np.zeros((2, 1)))
        with self.assertRaisesRegex(ValueError, "Pendulum-v1 x 3: the actions"):
            vec.step(np.array([[0.0], [np.nan], [0.0]]))
        discrete = bnl_swarm.make_vec("Acrobot-v1", 2)
        self.assertEqual(discrete.action_space.shape, (2,))
        with self.assertRaisesRegex(ValueError, r"action 1 is 3, must be in \[0, 3\)"):
            discrete.step(np.array([0, 3]))
        self.assertTrue(np.array_equal(before, vec.get_state()[0]))


if __name__ == "__main__":
    unittest.main()
