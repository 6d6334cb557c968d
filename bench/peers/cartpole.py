"""CartPole-v1 in plain Python, written from Gymnasium's documented dynamics (Gymnasium is not
installed here), for the PyTorch peer of `bnl-bench mdp` (cleanrl_dqn_cartpole.py).

Dynamics (Barto, Sutton & Anderson 1983, as Gymnasium's CartPoleEnv): state (x, x_dot, theta,
theta_dot) in m, m/s, rad, rad/s; gravity 9.8 m/s^2, cart 1.0 kg, pole 0.1 kg, half-length
0.5 m, push force +-10 N, explicit Euler with tau = 0.02 s. Reward 1 per step; the episode
terminates when |x| > 2.4 m or |theta| > 12 degrees and is truncated after 500 steps (v1). A
reset draws every state variable from U(-0.05, 0.05).
"""

import math

import numpy as np

GRAVITY = 9.8
CART_MASS = 1.0
POLE_MASS = 0.1
TOTAL_MASS = CART_MASS + POLE_MASS
HALF_LENGTH = 0.5
POLE_MASS_LENGTH = POLE_MASS * HALF_LENGTH
FORCE = 10.0
TAU = 0.02
THETA_LIMIT = 12.0 * 2.0 * math.pi / 360.0
X_LIMIT = 2.4
MAX_STEPS = 500
OBS_DIM = 4
NUM_ACTIONS = 2


class CartPole:
    """One CartPole-v1 episode at a time; observations are float32 arrays of shape (4,)."""

    def __init__(self, rng: np.random.Generator):
        self._rng = rng
        self._state = (0.0, 0.0, 0.0, 0.0)
        self._steps = 0

    def reset(self) -> np.ndarray:
        self._state = tuple(float(v) for v in self._rng.uniform(-0.05, 0.05, size=OBS_DIM))
        self._steps = 0
        return np.array(self._state, dtype=np.float32)

    def step(self, action: int):
        """Returns (observation, reward, terminated, truncated)."""
        x, x_dot, theta, theta_dot = self._state
        force = FORCE if action == 1 else -FORCE
        cos_t = math.cos(theta)
        sin_t = math.sin(theta)
        temp = (force + POLE_MASS_LENGTH * theta_dot * theta_dot * sin_t) / TOTAL_MASS
        theta_acc = (GRAVITY * sin_t - cos_t * temp) / (
            HALF_LENGTH * (4.0 / 3.0 - POLE_MASS * cos_t * cos_t / TOTAL_MASS))
        x_acc = temp - POLE_MASS_LENGTH * theta_acc * cos_t / TOTAL_MASS
        x += TAU * x_dot
        x_dot += TAU * x_acc
        theta += TAU * theta_dot
        theta_dot += TAU * theta_acc
        self._state = (x, x_dot, theta, theta_dot)
        self._steps += 1
        terminated = abs(x) > X_LIMIT or abs(theta) > THETA_LIMIT
        truncated = self._steps >= MAX_STEPS and not terminated
        return np.array(self._state, dtype=np.float32), 1.0, terminated, truncated
