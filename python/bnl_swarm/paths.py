"""Where the package finds the ``swarm`` program and the shipped data (configs/, models/).

In a build tree the package lives in <build>/python/bnl_swarm and the programs in <build>/bin;
installed, in <prefix>/lib/python3/dist-packages/bnl_swarm with the programs in <prefix>/bin and
the data in <prefix>/share/bnl-swarm. BNL_SWARM_BIN overrides the program's path.
"""

import os
import shutil
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def _build_tree_source():
    try:
        from ._build_tree import SOURCE_DIR  # written by python/CMakeLists.txt, never installed
    except ImportError:
        return None
    return Path(SOURCE_DIR)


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
    under the installed share/bnl-swarm or the source tree of this build."""
    p = Path(relative)
    if p.exists() or p.is_absolute():
        return p
    roots = [_PACKAGE.parents[3] / "share" / "bnl-swarm", Path("/usr/share/bnl-swarm")]
    source = _build_tree_source()
    if source is not None:
        roots.insert(0, source)
    for root in roots:
        if (root / p).exists():
            return root / p
    raise FileNotFoundError(f"{relative}: not in the current folder nor in "
                            + ", ".join(str(r) for r in roots))
