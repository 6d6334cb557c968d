"""CartPole-v1 in pure Python, written here from ../shared/specs/envs.md ("CartPole-v1"), the way
Gymnasium computes it: float64 Python numbers, math.sin/cos, explicit Euler, the old state on the
right-hand side, strict termination thresholds, a 500-step limit and a float32 observation.

It is the baseline of bench/python/bench_python.py and the reference episode recorder of
tests/python/test_gymnasium_replay.py (the numbers Gymnasium would record from the same state and
actions). Reset draws from Python's random.Random, not numpy's PCG64: only set_state is compared.
"""

import math
import random
import struct

GRAVITY = 9.8
MASS_CART = 1.0
MASS_POLE = 0.1
TOTAL_MASS = MASS_POLE + MASS_CART
LENGTH = 0.5
POLE_MASS_LENGTH = MASS_POLE * LENGTH
FORCE_MAG = 10.0
TAU = 0.02
THETA_THRESHOLD = 12 * 2 * math.pi / 360
X_THRESHOLD = 2.4
MAX_STEPS = 500

_F32 = struct.Struct("f")


def float32(x):
    """x rounded to float32 (numpy's astype(np.float32)), as a Python float."""
    return _F32.unpack(_F32.pack(x))[0]


class PureCartPole:
    def __init__(self):
        self.state = (0.0, 0.0, 0.0, 0.0)
        self.steps = 0
        self.terminated = False
        self._rng = random.Random(0)

    def reset(self, seed=None):
        if seed is not None:
            self._rng = random.Random(seed)
        self.state = tuple(self._rng.uniform(-0.05, 0.05) for _ in range(4))
        self.steps = 0
        self.terminated = False
        return [float32(v) for v in self.state], {}

    def set_state(self, state, steps=0):
        self.state = tuple(float(v) for v in state)
        self.steps = steps
        self.terminated = False

    def step(self, action):
        if action not in (0, 1):
            raise ValueError("action must be 0 or 1")
        x, x_dot, theta, theta_dot = self.state
        force = FORCE_MAG if action == 1 else -FORCE_MAG
        costheta = math.cos(theta)
        sintheta = math.sin(theta)
        temp = (force + POLE_MASS_LENGTH * theta_dot**2 * sintheta) / TOTAL_MASS
        thetaacc = (GRAVITY * sintheta - costheta * temp) / (
            LENGTH * (4.0 / 3.0 - MASS_POLE * costheta**2 / TOTAL_MASS))
        xacc = temp - POLE_MASS_LENGTH * thetaacc * costheta / TOTAL_MASS
        x = x + TAU * x_dot
        x_dot = x_dot + TAU * xacc
        theta = theta + TAU * theta_dot
        theta_dot = theta_dot + TAU * thetaacc
        self.state = (x, x_dot, theta, theta_dot)
        self.steps += 1
        was_terminated = self.terminated
        self.terminated = (x < -X_THRESHOLD or x > X_THRESHOLD
                           or theta < -THETA_THRESHOLD or theta > THETA_THRESHOLD)
        reward = 0.0 if was_terminated else 1.0
        truncated = self.steps >= MAX_STEPS
        return [float32(v) for v in self.state], reward, self.terminated, truncated, {}
