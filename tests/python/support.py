"""What every Python test shares: the source tree (BNL_SOURCE_DIR, set by ctest; else this
file's tree), the swarm program of this build (BNL_SWARM_BIN) and a temporary folder."""

import os
import sys
import tempfile
import unittest
from pathlib import Path

SOURCE_DIR = Path(os.environ.get("BNL_SOURCE_DIR", Path(__file__).resolve().parents[2]))
sys.path.insert(0, str(SOURCE_DIR / "bench" / "python"))


def source(relative):
    return SOURCE_DIR / relative


class TempDirTest(unittest.TestCase):
    """A test case with self.tmp, a fresh folder removed afterwards."""

    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="bnl_python_test_")
        self.tmp = Path(self._tmp.name)

    def tearDown(self):
        self._tmp.cleanup()
