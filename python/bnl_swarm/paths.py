"""Where the package finds the ``swarm`` program and the shipped data (configs/, models/).

In a build tree the package lives in <build>/python/bnl_swarm and the programs in <build>/bin;
installed, in <prefix>/lib/python3/dist-packages/bnl_swarm with the programs in <prefix>/bin and
the data in <prefix>/share/bnl-swarm. BNL_SWARM_BIN overrides the program's path.
"""

import os
import shutil
from pathlib import Path

from . import _core

_PACKAGE = Path(__file__).resolve().parent


def _programs_folder():
    """The folder the C++ programs of this package run from: <build>/bin in a build tree,
    <prefix>/bin installed. The data-path rule starts from it."""
    build_tree = _PACKAGE.parent.parent / "bin"
    return build_tree if (build_tree / "swarm").exists() else _PACKAGE.parents[3] / "bin"


def swarm_program():
    """The path of the ``swarm`` program; FileNotFoundError naming the places tried."""
    candidates = []
    if os.environ.get("BNL_SWARM_BIN"):
        candidates.append(Path(os.environ["BNL_SWARM_BIN"]))
    candidates.append(_PACKAGE.parent.parent / "bin" / "swarm")  # build tree
    candidates.append(_PACKAGE.parents[3] / "bin" / "swarm")  # <prefix>/lib/python3/dist-packages
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return c
    on_path = shutil.which("swarm")
    if on_path:
        return Path(on_path)
    raise FileNotFoundError("cannot find the swarm program (tried "
                            + ", ".join(str(c) for c in candidates)
                            + " and PATH); set BNL_SWARM_BIN")


def data_path(relative):
    """``relative`` (e.g. "configs/scenarios/formation_side.yaml") as given when it exists, else
    where the C++ programs find it (cli/data_path.hpp: the install prefix's share/bnl-swarm, then
    the source tree holding the build folder); FileNotFoundError naming the places tried."""
    p = Path(relative)
    found = Path(_core.resolve_data_path(p, _programs_folder()))
    if found.exists() or found.is_absolute():
        return found
    roots = _core.project_data_folders(_programs_folder())
    raise FileNotFoundError(f"{relative}: not in the current folder nor in "
                            + ", ".join(str(r) for r in roots))
