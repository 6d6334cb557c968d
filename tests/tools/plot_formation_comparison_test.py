"""tools/plot_formation_comparison.py's own logic, without drawing: the /usr/bin/time -v parser
that gives each training leg's wall and CPU seconds, and the protocol's paired verdict rule of
docs/results/formation_comparison.md. Run: /usr/bin/python3 -m unittest (from tests/tools, with
PYTHONPATH=tools)."""
import os
import tempfile
import unittest

import plot_formation_comparison as report

TIME_V = """\tCommand being timed: "nice -n 19 swarm run --resume x --episodes 600"
\tUser time (seconds): 48.57
\tSystem time (seconds): 1.42
\tPercent of CPU this job got: 6%
\tElapsed (wall clock) time (h:mm:ss or m:ss): 12:03.37
\tMaximum resident set size (kbytes): 99956
"""


class ParseTimeTest(unittest.TestCase):
    def test_minutes_and_seconds(self):
        got = report.parse_time_v(TIME_V)
        self.assertAlmostEqual(got["wall_s"], 12 * 60 + 3.37, places=9)
        self.assertAlmostEqual(got["cpu_s"], 48.57 + 1.42, places=9)

    def test_hours(self):
        got = report.parse_time_v(TIME_V.replace("12:03.37", "1:02:03"))
        self.assertAlmostEqual(got["wall_s"], 3600 + 2 * 60 + 3, places=9)

    def test_a_file_that_is_not_a_report_is_refused(self):
        with self.assertRaises(ValueError):
            report.parse_time_v("Command exited with non-zero status 1\n")

    def test_a_run_sums_its_legs(self):
        with tempfile.TemporaryDirectory() as run:
            os.makedirs(os.path.join(run, "kept"))
            for name, wall in (("time_300_1.txt", "1:00.00"), ("time_600_2.txt", "0:30.50")):
                with open(os.path.join(run, "kept", name), "w") as f:
                    f.write(TIME_V.replace("12:03.37", wall))
            got = report.run_cost(run)
            self.assertAlmostEqual(got["wall_s"], 90.5, places=9)
            self.assertAlmostEqual(got["cpu_s"], 2 * 49.99, places=9)


class PairedVerdictTest(unittest.TestCase):
    def test_ahead_in_the_mean_and_on_two_of_three_seeds_holds(self):
        self.assertEqual(report.paired_verdict({1: 0.9, 2: 0.8, 3: 0.1}, {1: 0.5, 2: 0.5, 3: 0.2}),
                         "holds")

    def test_ahead_on_two_seeds_but_behind_in_the_mean_is_not_separated(self):
        self.assertEqual(report.paired_verdict({1: 0.6, 2: 0.6, 3: 0.0}, {1: 0.5, 2: 0.5, 3: 0.9}),
                         "not separated")

    def test_behind_that_way_is_contradicted(self):
        self.assertEqual(report.paired_verdict({1: 0.1, 2: 0.2, 3: 0.3}, {1: 0.5, 2: 0.5, 3: 0.2}),
                         "contradicted")

    def test_ties_lead_nobody(self):
        self.assertEqual(report.paired_verdict({1: 0.5, 2: 0.5, 3: 0.9}, {1: 0.5, 2: 0.5, 3: 0.1}),
                         "not separated")

    def test_fewer_collisions_are_better(self):
        self.assertEqual(report.paired_verdict({1: 0.1, 2: 0.1, 3: 0.1}, {1: 0.3, 2: 0.3, 3: 0.3},
                                               higher_is_better=False), "holds")

    def test_only_common_seeds_are_paired(self):
        self.assertEqual(report.paired_verdict({1: 0.9}, {2: 0.1}), "-")


class FirstReachingTest(unittest.TestCase):
    def test_the_first_window_at_or_above_the_threshold(self):
        curve = {"episode": [50, 51, 52, 53], "success": [0.4, 0.5, 0.3, 0.8]}
        self.assertEqual(report.first_reaching(curve, 0.5), 51)
        self.assertEqual(report.first_reaching(curve, 0.8), 53)
        self.assertIsNone(report.first_reaching(curve, 0.9))


def decision(episode, tick, robot, action, explored):
    return {"episode": str(episode), "tick": str(tick), "robot_id": str(robot),
            "action": str(action), "explored": explored}


class DecisionHabitsTest(unittest.TestCase):
    def test_switches_count_consecutive_ticks_of_one_robot_in_one_episode(self):
        rows = [decision(0, 0, 0, 3, "0"), decision(0, 0, 1, 5, "1"),
                decision(0, 1, 0, 3, "0"), decision(0, 1, 1, 6, "1"),  # robot 1 switches
                decision(0, 2, 0, 4, "1"),                              # robot 0 switches
                decision(0, 4, 0, 9, "0"),   # tick 3 missing: no pair
                decision(1, 0, 0, 1, "")]    # a new episode: no pair, no learned decision
        non_greedy, switches = report.decision_habits(rows)
        self.assertAlmostEqual(non_greedy, 3 / 6, places=12)
        self.assertAlmostEqual(switches, 2 / 3, places=12)

    def test_no_rows_give_nothing(self):
        self.assertEqual(report.decision_habits([]), (None, None))


if __name__ == "__main__":
    unittest.main()
