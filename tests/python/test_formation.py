"""bnl_swarm.FormationEnv: PettingZoo's Parallel API shape, errors, determinism, and the same
bytes as `swarm run/eval --transport inproc` for the same seed and policy or actions."""

import csv
import subprocess
import unittest

import numpy as np

import support
import bnl_swarm

NO_OBSTACLES = support.source("configs/scenarios/formation_no_obstacles.yaml")
SPREAD = support.source("configs/scenarios/formation_spread.yaml")
SHIPPED = support.source("models/bnl_ids_formation.ckpt")


def swarm(*args):
    done = subprocess.run([str(bnl_swarm.swarm_program()), *map(str, args), "--progress", "off"],
                          capture_output=True, text=True)
    if done.returncode != 0:
        raise AssertionError(f"swarm {' '.join(map(str, args))}: {done.stderr}")


def play(env, seed, episodes, policy):
    """Plays `episodes` episodes from reset(seed); policy(env, episode, tick) -> actions."""
    for episode in range(episodes):
        env.reset(seed=seed) if episode == 0 else env.reset()
        tick = 0
        while env.agents:
            env.step(policy(env, episode, tick))
            tick += 1


class ApiShapeTest(unittest.TestCase):
    def test_parallel_api(self):
        env = bnl_swarm.FormationEnv(SPREAD)
        self.assertEqual(env.possible_agents, ["robot_0", "robot_1", "robot_2", "robot_3"])
        self.assertEqual(env.agents, [])
        observations, infos = env.reset(seed=4)
        self.assertEqual(env.agents, env.possible_agents)
        self.assertEqual(set(observations), set(env.agents))
        self.assertEqual(set(infos), set(env.agents))
        for agent in env.agents:
            self.assertEqual(observations[agent].dtype, np.float32)
            self.assertEqual(observations[agent].shape, env.observation_space(agent).shape)
            self.assertEqual(env.action_space(agent).n, env.num_actions)
        self.assertEqual(env.corrections.shape, (env.num_actions, 2))
        out = env.step({a: env.action_space(a).sample() for a in env.agents})
        self.assertEqual(len(out), 5)
        for part in out:
            self.assertEqual(set(part), set(env.possible_agents))
        rewards = out[1]
        self.assertTrue(all(isinstance(r, float) for r in rewards.values()))
        state = env.state()
        self.assertEqual(state["tick"], 1)
        self.assertEqual(state["bodies"].shape[1], 6)

    def test_episode_ends_and_agents_empty(self):
        env = bnl_swarm.FormationEnv(NO_OBSTACLES)
        env.reset(seed=1)
        steps = 0
        while env.agents:
            _, _, terminations, truncations, _ = env.step(None)
            steps += 1
        self.assertTrue(all(terminations.values()) or all(truncations.values()))
        self.assertLessEqual(steps, env.max_steps)
        self.assertEqual(env.last_episode()["ticks"], steps)
        self.assertEqual(env.metrics()["episodes"], 1)


class ErrorTest(unittest.TestCase):
    def setUp(self):
        self.env = bnl_swarm.FormationEnv(SPREAD)
        self.env.reset(seed=0)
        self.all_zero = {a: 0 for a in self.env.agents}

    def step_with(self, agent, action):
        actions = dict(self.all_zero)
        actions[agent] = action
        return self.env.step(actions)

    def test_wrong_actions_are_value_errors(self):
        with self.assertRaisesRegex(ValueError, r"robot_1's action \(a raw correction.*shape \(2,\), got shape \(3,\)"):
            self.step_with("robot_1", [0.1, 0.0, 0.0])
        with self.assertRaisesRegex(ValueError, r"index 99 is outside the action set \[0, "):
            self.step_with("robot_2", 99)
        with self.assertRaisesRegex(ValueError, "must be finite"):
            self.step_with("robot_0", [float("inf"), 0.0])
        with self.assertRaisesRegex(ValueError, "no action for robot_3"):
            self.env.step({"robot_0": 0, "robot_1": 0, "robot_2": 0})
        with self.assertRaisesRegex(ValueError, "unknown agent 'robot_9'"):
            self.env.step({**self.all_zero, "robot_9": 0})
        with self.assertRaisesRegex(ValueError, "must be a dict"):
            self.env.step([0, 0, 0, 0])
        # Nothing moved.
        self.assertEqual(self.env.state()["tick"], 0)

    def test_step_after_the_end(self):
        env = bnl_swarm.FormationEnv(NO_OBSTACLES)
        with self.assertRaisesRegex(RuntimeError, "call reset"):
            env.step(None)

    def test_bad_config_and_checkpoint(self):
        with self.assertRaisesRegex(ValueError, "nope.yaml"):
            bnl_swarm.FormationEnv("nope.yaml")
        with self.assertRaisesRegex(ValueError, "missing.ckpt"):
            bnl_swarm.FormationEnv(SPREAD, checkpoint="missing.ckpt")


class DeterminismTest(unittest.TestCase):
    def trace(self, seed):
        env = bnl_swarm.FormationEnv(SPREAD)
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(0)
        out = [np.concatenate([obs[a] for a in env.agents])]
        while env.agents and len(out) < 40:
            obs, rewards, _, _, _ = env.step(
                {a: int(rng.integers(env.num_actions)) for a in env.agents})
            out.append(np.concatenate([obs[a] for a in env.possible_agents]
                                      + [np.array(list(rewards.values()))]))
        return np.concatenate(out)

    def test_same_seed_same_trajectory(self):
        self.assertTrue(np.array_equal(self.trace(5), self.trace(5)))
        self.assertFalse(np.array_equal(self.trace(5), self.trace(6)))


def read_decisions(path):
    actions = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            actions[(int(row["episode"]), int(row["tick"]), int(row["robot_id"]))] = int(row["action"])
    return actions


class SameAsInprocTest(support.TempDirTest):
    def assertSameFile(self, a, b):
        self.assertEqual(a.read_bytes(), b.read_bytes(), f"{a} differs from {b}")

    def test_consensus_run(self):
        swarm("run", NO_OBSTACLES, "--transport", "inproc", "--out", self.tmp / "cpp",
              "--episodes", 2, "--seed", 21)
        env = bnl_swarm.FormationEnv(NO_OBSTACLES, record=self.tmp / "py")
        play(env, 21, 2, lambda env, e, t: None)
        for name in ("trajectories.csv", "episodes.csv"):
            self.assertSameFile(self.tmp / "cpp" / name, self.tmp / "py" / name)
        # The zero correction, given raw, is the consensus policy too.
        raw = bnl_swarm.FormationEnv(NO_OBSTACLES, record=self.tmp / "raw")
        play(raw, 21, 2, lambda env, e, t: {a: [0.0, 0.0] for a in env.agents})
        self.assertSameFile(self.tmp / "cpp" / "trajectories.csv",
                            self.tmp / "raw" / "trajectories.csv")

    def test_shipped_checkpoint_as_swarm_eval(self):
        swarm("eval", SPREAD, "--checkpoint", SHIPPED, "--transport", "inproc",
              "--out", self.tmp / "eval", "--episodes", 2, "--seed", 1001)
        # The frozen policy acting from Python (actions None), exactly as swarm eval.
        env = bnl_swarm.FormationEnv(SPREAD, checkpoint=SHIPPED, record=self.tmp / "policy")
        self.assertEqual(env.policy, "bnl-ids")
        play(env, 1001, 2, lambda env, e, t: None)
        for name in ("trajectories.csv", "episodes.csv", "decisions.csv"):
            self.assertSameFile(self.tmp / "eval" / name, self.tmp / "policy" / name)
        # The learned policy's actions, replayed as indices into the action set.
        chosen = read_decisions(self.tmp / "eval" / "decisions.csv")
        replay = bnl_swarm.FormationEnv(SPREAD, record=self.tmp / "actions")
        play(replay, 1001, 2, lambda env, e, t: {
            a: chosen[(e, t, i)] for i, a in enumerate(env.possible_agents)})
        self.assertSameFile(self.tmp / "eval" / "trajectories.csv",
                            self.tmp / "actions" / "trajectories.csv")


if __name__ == "__main__":
    unittest.main()
