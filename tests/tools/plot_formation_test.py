"""tools/plot_formation.py's own arithmetic, without matplotlib's drawing: the training wall time
across a --resume (episode_times.csv restarts at 0 with each command) and what --run reads from
a run folder's config.yaml. Run: /usr/bin/python3 -m unittest (from tests/tools, with
PYTHONPATH=tools)."""
import os
import tempfile
import unittest

import plot_formation


class TrainingSecondsTest(unittest.TestCase):
    def test_a_resumed_run_continues_the_clock(self):
        # Episodes 0-1 in the first command (0.08 s, 0.2 s), 2-4 in the resumed one.
        got = plot_formation.training_seconds({0: 0.08, 1: 0.2, 2: 0.1, 3: 0.17, 4: 0.27})
        want = {0: 0.08, 1: 0.2, 2: 0.3, 3: 0.37, 4: 0.47}
        self.assertEqual(sorted(got), sorted(want))
        for episode, seconds in want.items():
            self.assertAlmostEqual(got[episode], seconds, places=12)
        times = [got[e] for e in sorted(got)]
        self.assertEqual(times, sorted(times))

    def test_one_command_is_left_as_it_is(self):
        self.assertEqual(plot_formation.training_seconds({0: 1.0, 1: 2.5}), {0: 1.0, 1: 2.5})


class RunConfigTest(unittest.TestCase):
    def test_reads_the_policy_seed_and_scenario_of_config_yaml(self):
        with tempfile.TemporaryDirectory() as run:
            with open(os.path.join(run, "config.yaml"), "w") as f:
                f.write('scenario:\n  name: "formation_opposite"\n  formations:\n'
                        '    - name: deeper\n      seed: 99\nrun:\n  episodes: 5\n'
                        '  seed: 7  # master seed\n  policy: bnl-ids\n')
            self.assertEqual(plot_formation.run_config(run),
                             {"scenario": "formation_opposite", "seed": "7", "policy": "bnl-ids"})

    def test_a_folder_without_config_yaml_gives_nothing(self):
        with tempfile.TemporaryDirectory() as run:
            self.assertEqual(plot_formation.run_config(run), {})


if __name__ == "__main__":
    unittest.main()
