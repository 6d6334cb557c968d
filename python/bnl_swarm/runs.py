"""Runs from Python: ``run`` starts ``swarm run`` / ``swarm eval`` (the built or installed
program, as a subprocess) and ``load_run`` reads a run folder (docs/run_folder.md) into numpy
arrays."""

import csv
import json
import subprocess
from pathlib import Path

import numpy as np

from .paths import swarm_program


class RunError(RuntimeError):
    """swarm exited with a failure; ``returncode`` and ``stderr`` say how."""

    def __init__(self, command, returncode, stderr):
        super().__init__(f"{' '.join(command)} exited with {returncode}: {stderr.strip()}")
        self.returncode = returncode
        self.stderr = stderr


def run(config, out, transport="inproc", episodes=None, seed=None, policy=None, checkpoint=None,
        force=False, timeout=None):
    """Runs CONFIG into the run folder ``out`` and returns ``load_run(out)``. With
    ``checkpoint`` it is ``swarm eval`` (the policy comes from the checkpoint). Raises RunError
    (with swarm's message) when swarm fails."""
    verb = "eval" if checkpoint is not None else "run"
    command = [str(swarm_program()), verb, str(config), "--out", str(out),
               "--transport", transport, "--progress", "off"]
    if checkpoint is not None:
        command += ["--checkpoint", str(checkpoint)]
    if policy is not None:
        if checkpoint is not None:
            raise ValueError("run: policy comes from the checkpoint in an evaluation")
        command += ["--policy", policy]
    if episodes is not None:
        command += ["--episodes", str(int(episodes))]
    if seed is not None:
        command += ["--seed", str(int(seed))]
    if force:
        command.append("--force")
    done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    if done.returncode != 0:
        raise RunError(command, done.returncode, done.stderr)
    return load_run(out)


class Run:
    """A run folder read into memory: ``metrics`` (metrics.json as a dict), ``config_text``,
    and the CSV files as dicts of numpy arrays keyed by column (``episodes``, ``trajectories``,
    ``decisions``; None when the file is absent). Text columns (``end``, ``kind``) are arrays of
    str."""

    def __init__(self, folder, metrics, config_text, episodes, trajectories, decisions):
        self.folder = folder
        self.metrics = metrics
        self.config_text = config_text
        self.episodes = episodes
        self.trajectories = trajectories
        self.decisions = decisions

    def __repr__(self):
        n = 0 if self.episodes is None else len(self.episodes["episode"])
        return f"bnl_swarm.Run({str(self.folder)!r}, {n} episodes)"


_TEXT_COLUMNS = {"end", "kind"}


def read_csv(path):
    """A CSV file of the run folder as {column: numpy array}; integers stay integers, empty
    cells (decisions.csv) read as NaN."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file (no header)")
    header, body = rows[0], rows[1:]
    columns = {}
    for i, name in enumerate(header):
        cells = [r[i] for r in body]
        if name in _TEXT_COLUMNS:
            columns[name] = np.array(cells, dtype=str)
        elif all(c.lstrip("-").isdigit() for c in cells):
            columns[name] = np.array([int(c) for c in cells], dtype=np.int64)
        else:
            columns[name] = np.array([float(c) if c else np.nan for c in cells], dtype=np.float64)
    return columns


def load_run(folder):
    """Reads run folder ``folder``; FileNotFoundError when it holds no run."""
    folder = Path(folder)
    if not (folder / "episodes.csv").is_file():
        raise FileNotFoundError(f"{folder}: not a run folder (no episodes.csv)")
    metrics_file = folder / "metrics.json"
    metrics = json.loads(metrics_file.read_text()) if metrics_file.is_file() else None
    config_file = folder / "config.yaml"
    config_text = config_file.read_text() if config_file.is_file() else None

    def optional(name):
        return read_csv(folder / name) if (folder / name).is_file() else None

    return Run(folder, metrics, config_text, read_csv(folder / "episodes.csv"),
               optional("trajectories.csv"), optional("decisions.csv"))
