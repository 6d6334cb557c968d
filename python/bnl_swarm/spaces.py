"""Gymnasium-shaped spaces (Box, Discrete, MultiDiscrete) without importing Gymnasium.

They carry what Gymnasium's spaces carry for a user: ``shape``, ``dtype``, ``low``/``high`` (Box)
or ``n`` (Discrete), ``contains`` and a seeded ``sample``. When ``gymnasium`` is importable,
``to_gymnasium`` gives the equal Gymnasium space (the envs return those then).
"""

import numpy as np


class Box:
    """Values in [low, high] (elementwise), of ``shape`` and ``dtype``."""

    def __init__(self, low, high, shape, dtype):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def sample(self):
        # Unbounded entries are drawn from a standard normal, as Gymnasium does.
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        draw = self._rng.uniform(low, high)
        unbounded = ~(np.isfinite(self.low) & np.isfinite(self.high))
        draw[unbounded] = self._rng.normal(size=int(unbounded.sum()))
        return draw.astype(self.dtype)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Discrete:
    """The integers 0 .. n-1."""

    def __init__(self, n):
        self.n = int(n)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n

    def sample(self):
        return int(self._rng.integers(self.n))

    def __repr__(self):
        return f"Discrete({self.n})"


class MultiDiscrete:
    """One integer in 0 .. nvec[i]-1 per entry (the action space of a vector of Discrete envs)."""

    def __init__(self, nvec):
        self.nvec = np.asarray(nvec, dtype=np.int64)
        self.shape = self.nvec.shape
        self.dtype = np.dtype(np.int64)
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= 0) and np.all(x < self.nvec))

    def sample(self):
        return self._rng.integers(self.nvec)

    def __repr__(self):
        return f"MultiDiscrete({self.nvec.tolist()})"


def to_gymnasium(space):
    """The Gymnasium space equal to ``space`` if gymnasium is importable, else ``space``."""
    try:
        from gymnasium import spaces as gym_spaces
    except ImportError:
        return space
    if isinstance(space, Box):
        return gym_spaces.Box(space.low, space.high, space.shape, space.dtype)
    if isinstance(space, Discrete):
        return gym_spaces.Discrete(space.n)
    return gym_spaces.MultiDiscrete(space.nvec)
