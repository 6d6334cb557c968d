"""The learning core from Python: BayesLinReg against its closed form, the bandit agents, the MDP
agent and a checkpoint round trip."""

import unittest

import numpy as np

import support
import bnl_swarm


class BayesLinRegTest(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(0)
        self.phi = rng.normal(size=(40, 3))
        self.y = self.phi @ np.array([0.5, -1.0, 2.0]) + 0.1 * rng.normal(size=40)
        self.lam = 0.25

    def test_fit_is_the_closed_form_posterior(self):
        model = bnl_swarm.BayesLinReg(3, lambda_prior=self.lam, a0=6.0, b0=6.0)
        model.fit(self.phi, self.y)
        precision = self.lam * np.eye(3) + self.phi.T @ self.phi
        mu = np.linalg.solve(precision, self.phi.T @ self.y)
        np.testing.assert_allclose(model.mean, mu, rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(model.precision, precision, rtol=1e-10)
        self.assertEqual(model.count, 40)
        self.assertAlmostEqual(model.a, 6.0 + 40 / 2)
        b = 6.0 + 0.5 * (self.y @ self.y - mu @ precision @ mu)
        self.assertAlmostEqual(model.b, b, places=8)
        x = np.array([0.3, -0.2, 1.0])
        mean, zeta2 = model.predict(x)
        self.assertAlmostEqual(mean, mu @ x, places=10)
        self.assertAlmostEqual(zeta2, x @ np.linalg.solve(precision, x), places=12)  # Eq. 7
        _, scaled = model.predict(x, scale="noise-scaled")
        self.assertAlmostEqual(scaled, zeta2 * b / (model.a - 1), places=10)
        means, variances = model.predict(self.phi[:5])
        self.assertEqual(means.shape, (5,))
        self.assertAlmostEqual(variances[2], model.predict(self.phi[2])[1], places=14)

    def test_updates_equal_fit(self):
        fitted = bnl_swarm.BayesLinReg(3, lambda_prior=self.lam)
        fitted.fit(self.phi, self.y)
        updated = bnl_swarm.BayesLinReg(3, lambda_prior=self.lam)
        for x, y in zip(self.phi, self.y):
            updated.update(x, y)
        np.testing.assert_allclose(updated.mean, fitted.mean, rtol=1e-9)

    def test_samples_are_seeded_and_centred(self):
        model = bnl_swarm.BayesLinReg(3, lambda_prior=self.lam)
        model.fit(self.phi, self.y)
        a = model.sample(bnl_swarm.Rng(1), scale="unit")
        b = model.sample(bnl_swarm.Rng(1), scale="unit")
        self.assertTrue(np.array_equal(a, b))
        # kUnit draws are N(mu, Lambda^-1): over 4000 draws each coordinate's mean is within
        # 5 standard errors (5 sqrt(Sigma_ii / 4000)) of mu.
        rng = bnl_swarm.Rng(2)
        draws = np.array([model.sample(rng, scale="unit") for _ in range(4000)])
        sigma = np.linalg.inv(model.precision)
        se = np.sqrt(np.diag(sigma) / 4000)
        self.assertTrue(np.all(np.abs(draws.mean(axis=0) - model.mean) < 5 * se))

    def test_errors(self):
        model = bnl_swarm.BayesLinReg(3)
        with self.assertRaisesRegex(ValueError, r"phi must have shape \(n, 3\), got shape \(4, 2\)"):
            model.fit(np.zeros((4, 2)), np.zeros(4))
        with self.assertRaisesRegex(ValueError, r"y must have shape \(4,\)"):
            model.fit(np.zeros((4, 3)), np.zeros(5))
        with self.assertRaisesRegex(ValueError, r"phi must have shape \(3,\)"):
            model.update([1.0, 2.0], 0.0)
        with self.assertRaisesRegex(ValueError, "scale must be"):
            model.predict(np.zeros(3), scale="big")
        with self.assertRaises(ValueError):
            bnl_swarm.BayesLinReg(0)


class BanditTest(unittest.TestCase):
    def test_agents_learn_a_two_armed_bandit(self):
        # Arm 1 pays 1, arm 0 pays 0, whatever the context: after 150 steps every method but
        # uniform plays arm 1 in at least 80 % of its last 50 decisions (uniform: about 50 %).
        for algorithm in ("bnl-ids", "bnl-ts", "greedy", "uniform"):
            with self.subTest(algorithm=algorithm):
                agent = bnl_swarm.BanditAgent(algorithm, 2, 2, bnl_swarm.Rng(0), initial_pulls=2)
                rng = bnl_swarm.Rng(1)
                contexts = np.random.default_rng(0).normal(size=(150, 2))
                actions = []
                for x in contexts:
                    a = agent.act(x, rng)
                    self.assertIn(a, (0, 1))
                    agent.observe(x, a, float(a), rng)
                    actions.append(a)
                share = np.mean(actions[-50:])
                if algorithm == "uniform":
                    self.assertLess(share, 0.8)
                else:
                    self.assertGreaterEqual(share, 0.8)

    def test_errors(self):
        with self.assertRaisesRegex(ValueError, "unknown bandit algorithm 'ucb'"):
            bnl_swarm.BanditAgent("ucb", 2, 2, bnl_swarm.Rng(0))
        agent = bnl_swarm.BanditAgent("greedy", 2, 2, bnl_swarm.Rng(0))
        with self.assertRaisesRegex(ValueError, r"context must have shape \(2,\)"):
            agent.act(np.zeros(3), bnl_swarm.Rng(0))
        with self.assertRaisesRegex(ValueError, r"action 2 is outside \[0, 2\)"):
            agent.observe(np.zeros(2), 2, 1.0, bnl_swarm.Rng(0))


def train_on_cartpole(algorithm, steps, seed=0):
    env = bnl_swarm.make("CartPole-v1")
    agent = bnl_swarm.MdpAgent(algorithm, 4, 2, bnl_swarm.Rng(seed), hidden_sizes=[16],
                               learning_starts=64, target_update_interval=100, batch_size=16)
    rng = bnl_swarm.Rng(seed + 1)
    obs, _ = env.reset(seed=seed)
    agent.start_episode(rng)
    for _ in range(steps):
        a = agent.act(obs, rng)
        next_obs, reward, terminated, truncated, _ = env.step(a)
        agent.observe(obs, a, reward, next_obs, terminated, rng)
        obs = next_obs
        if terminated or truncated:
            agent.end_episode()
            obs, _ = env.reset()
            agent.start_episode(rng)
    return agent


class MdpAgentTest(support.TempDirTest):
    def test_trains_on_its_schedule(self):
        for algorithm in ("bnl-ids", "bnl-ts", "dqn"):
            with self.subTest(algorithm=algorithm):
                agent = train_on_cartpole(algorithm, 300)
                self.assertEqual(agent.steps, 300)
                # learning_starts 64, one step per environment step after it.
                self.assertEqual(agent.train_steps, 300 - 64 + 1)
                self.assertGreaterEqual(agent.version, 2)

    def test_train_and_publish_on_demand(self):
        agent = train_on_cartpole("bnl-ids", 100)
        before = (agent.train_steps, agent.version)
        agent.train(25, bnl_swarm.Rng(9))
        self.assertEqual(agent.train_steps, before[0] + 25)
        self.assertEqual(agent.version, before[1])  # training alone does not publish
        obs = np.full(4, 0.05)
        agent.act(obs, bnl_swarm.Rng(1))
        values = agent.last_values.copy()
        agent.publish()
        self.assertEqual(agent.version, before[1] + 1)
        agent.act(obs, bnl_swarm.Rng(1))
        # The actor now evaluates the trained network, not the one published before.
        self.assertFalse(np.array_equal(values, agent.last_values))
        with self.assertRaisesRegex(ValueError, "steps must be >= 1"):
            agent.train(0, bnl_swarm.Rng(0))

    def test_checkpoint_round_trip(self):
        for algorithm in ("bnl-ids", "dqn"):
            with self.subTest(algorithm=algorithm):
                agent = train_on_cartpole(algorithm, 400)
                path = self.tmp / f"{algorithm}.ckpt"
                agent.save(path, task="CartPole-v1")
                policy = bnl_swarm.MdpPolicy(path)
                self.assertEqual((policy.policy, policy.task), (algorithm, "CartPole-v1"))
                self.assertEqual((policy.obs_dim, policy.num_actions), (4, 2))
                rng = bnl_swarm.Rng(5)
                for obs in np.random.default_rng(3).normal(scale=0.1, size=(50, 4)):
                    agent.act(obs, rng)
                    # The saved policy is greedy on the same C51 means.
                    self.assertEqual(policy.act(obs), agent.last_greedy)

    def test_shipped_formation_checkpoint_loads(self):
        policy = bnl_swarm.MdpPolicy(support.source("models/bnl_ids_formation.ckpt"))
        self.assertEqual((policy.obs_dim, policy.num_actions, policy.policy), (81, 20, "bnl-ids"))
        self.assertIn(policy.act(np.zeros(81)), range(20))

    def test_errors(self):
        with self.assertRaisesRegex(ValueError, "unknown MDP algorithm 'boot-dqn'"):
            bnl_swarm.MdpAgent("boot-dqn", 4, 2, bnl_swarm.Rng(0))
        agent = bnl_swarm.MdpAgent("dqn", 4, 2, bnl_swarm.Rng(0))
        with self.assertRaisesRegex(ValueError, r"obs must have shape \(4,\)"):
            agent.act(np.zeros(5), bnl_swarm.Rng(0))
        with self.assertRaisesRegex(ValueError, r"action 3 is outside \[0, 2\)"):
            agent.observe(np.zeros(4), 3, 1.0, np.zeros(4), False, bnl_swarm.Rng(0))
        with self.assertRaisesRegex(ValueError, "no.ckpt"):
            bnl_swarm.MdpPolicy(str(self.tmp / "no.ckpt"))


if __name__ == "__main__":
    unittest.main()
