"""tools/plot_unseen_success.py's own logic, without drawing: the success share of a run folder's
episodes.csv, and the refusal of a folder without episodes. Run: /usr/bin/python3 -m unittest
(from tests/tools, with PYTHONPATH=tools)."""
import os
import tempfile
import unittest

import plot_unseen_success as plot


def write_episodes(folder, ends):
    with open(os.path.join(folder, "episodes.csv"), "w") as f:
        f.write("episode,end,ticks\n")
        for i, end in enumerate(ends):
            f.write(f"{i},{end},10\n")


class SuccessPercentTest(unittest.TestCase):
    def test_the_share_of_successful_episodes(self):
        with tempfile.TemporaryDirectory() as run:
            write_episodes(run, ["success", "collision", "success", "timeout"])
            self.assertAlmostEqual(plot.success_percent(run), 50.0, places=12)

    def test_a_folder_without_episodes_is_refused(self):
        with tempfile.TemporaryDirectory() as run:
            write_episodes(run, [])
            with self.assertRaises(ValueError):
                plot.success_percent(run)
            with self.assertRaises(OSError):
                plot.success_percent(os.path.join(run, "missing"))

    def test_every_unseen_scene_is_drawn(self):
        here = os.path.dirname(os.path.abspath(__file__))
        unseen = os.path.join(here, "..", "..", "configs", "scenarios", "unseen")
        names = sorted(f[:-5] for f in os.listdir(unseen) if f.endswith(".yaml"))
        self.assertEqual(sorted(plot.SCENES), names)


if __name__ == "__main__":
    unittest.main()
