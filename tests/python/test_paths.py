"""bnl_swarm.data_path: the C++ programs' rule (cli/data_path.hpp), from any folder."""

import os
import unittest
from pathlib import Path

import support
import bnl_swarm
from bnl_swarm import _core

RELATIVE = "configs/scenarios/formation_side.yaml"


class DataPathTest(support.TempDirTest):
    def setUp(self):
        super().setUp()
        self._cwd = os.getcwd()
        os.chdir(self.tmp)  # a folder that holds none of the project's files

    def tearDown(self):
        os.chdir(self._cwd)
        super().tearDown()

    def test_finds_the_source_trees_file_from_a_foreign_folder(self):
        found = bnl_swarm.data_path(RELATIVE)
        self.assertTrue(found.is_absolute())
        self.assertTrue(found.samefile(support.source(RELATIVE)))

    def test_a_file_in_the_current_folder_comes_first(self):
        mine = Path(RELATIVE)
        mine.parent.mkdir(parents=True)
        mine.write_text("mine\n")
        self.assertEqual(bnl_swarm.data_path(RELATIVE), mine)

    def test_the_same_folders_as_the_programs(self):
        # The package's programs folder is the build's bin/, where the swarm program of this
        # build runs from: the folders tried are the ones the C++ rule gives it.
        swarm_dir = Path(os.environ["BNL_SWARM_BIN"]).resolve().parent
        folders = [Path(f).resolve() for f in _core.project_data_folders(swarm_dir)]
        self.assertIn(support.SOURCE_DIR.resolve(), folders)
        self.assertEqual(Path(_core.resolve_data_path(RELATIVE, swarm_dir)).resolve(),
                         support.source(RELATIVE).resolve())

    def test_missing_and_absolute(self):
        with self.assertRaisesRegex(FileNotFoundError, "no_such.yaml: not in the current folder"):
            bnl_swarm.data_path("configs/no_such.yaml")
        absolute = self.tmp / "absent.yaml"
        self.assertEqual(bnl_swarm.data_path(absolute), absolute)


if __name__ == "__main__":
    unittest.main()
