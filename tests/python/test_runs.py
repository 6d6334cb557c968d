"""bnl_swarm.run and bnl_swarm.load_run against a real `swarm run` (in process)."""

import unittest

import numpy as np

import support
import bnl_swarm

CONFIG = support.source("configs/scenarios/formation_no_obstacles.yaml")


class RunTest(support.TempDirTest):
    def test_run_and_load(self):
        run = bnl_swarm.run(CONFIG, out=self.tmp / "r", transport="inproc", episodes=2, seed=3)
        self.assertEqual(run.metrics["episodes"], 2)
        self.assertEqual(run.episodes["episode"].tolist(), [0, 1])
        self.assertTrue(set(run.episodes["end"]) <= {"success", "collision", "timeout"})
        t = run.trajectories
        self.assertEqual(list(t), ["episode", "tick", "robot_id", "kind", "x", "y", "vx", "vy",
                                   "heading"])
        self.assertEqual(t["x"].dtype, np.float64)
        self.assertEqual(t["tick"].dtype, np.int64)
        # One row per body per tick: 4 robots, ticks 0..ticks of each episode.
        rows = sum(4 * (n + 1) for n in run.episodes["ticks"])
        self.assertEqual(len(t["x"]), rows)
        self.assertIsNone(run.decisions)
        again = bnl_swarm.load_run(self.tmp / "r")
        self.assertTrue(np.array_equal(again.trajectories["x"], t["x"]))

    def test_failures(self):
        with self.assertRaises(FileNotFoundError):
            bnl_swarm.load_run(self.tmp)
        with self.assertRaisesRegex(bnl_swarm.RunError, "exited with 2"):
            bnl_swarm.run(self.tmp / "missing.yaml", out=self.tmp / "r")


if __name__ == "__main__":
    unittest.main()
