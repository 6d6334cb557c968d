"""The environments of docs/envs.md with Gymnasium's API shape.

``make(name)`` returns an ``Env``: ``reset(seed=None, options=None) -> (obs, info)``,
``step(action) -> (obs, reward, terminated, truncated, info)``, ``observation_space``,
``action_space``, ``get_state()`` / ``set_state(state, steps=None)`` (the full state in the
order of ``state_fields``, and the time limit's step count). ``make_vec(name, n)`` returns a
vector env that steps n copies in C++ in one call (``CartPoleVectorEnv`` for CartPole-v1,
``VectorEnv`` for the others).

reset() without a seed continues the env's random stream (seed 0 until a seeded reset), so a
run is reproducible from its seeds alone. The observation bounds of the C++ envs are not tracked:
``observation_space`` is unbounded (-inf, inf) with the right shape and dtype.
"""

import numpy as np

from . import _core
from .spaces import Box, Discrete, MultiDiscrete, to_gymnasium

# Every id of docs/envs.md, and whether its actions are discrete.
DISCRETE_ENVS = (
    "CartPole-v1", "Acrobot-v1", "MountainCar-v0", "LunarLander-v2",
    "DoorKey-5x5", "DoorKey-6x6", "DoorKey-8x8", "DoorKey-16x16",
    "MiniGrid-DoorKey-5x5-v0", "MiniGrid-DoorKey-6x6-v0", "MiniGrid-DoorKey-8x8-v0",
    "MiniGrid-DoorKey-16x16-v0",
)
CONTINUOUS_ENVS = (
    "MountainCarContinuous-v0", "Pendulum-v1", "SparsePendulum-v1", "MoreSparsePendulum-v1",
    "HalfCheetah-v4",
)
ENV_IDS = DISCRETE_ENVS + CONTINUOUS_ENVS


class Env(_core.GymEnv):
    """One environment (python/gym_env.hpp). ``reward_noise=True``: paper §VII-B's training
    rewards r + eps, eps ~ N(0, 0.1 |r|); the noise-free reward is in ``info["raw_reward"]``."""

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, name, reward_noise=False, reward_noise_scale=0.1):
        super().__init__(name, reward_noise, reward_noise_scale)
        self.spec_id = name
        unbounded = np.float32(np.inf)
        self.observation_space = to_gymnasium(
            Box(-unbounded, unbounded, (self.obs_dim,), np.float32))
        if self.discrete:
            self.action_space = to_gymnasium(Discrete(self.action_count))
        else:
            self.action_space = to_gymnasium(
                Box(self.action_low, self.action_high, (self.action_count,), np.float64))

    def reset(self, *, seed=None, options=None):
        return _core.GymEnv.reset(self, seed)

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"bnl_swarm.Env({self.name!r})"


class CartPoleVectorEnv(_core.CartPoleVec):
    """n copies of CartPole-v1 (python/cartpole_vec.hpp): ``step(actions)`` takes an integer
    array (n,) and returns (obs (n, 4) float32, rewards (n,), terminated (n,), truncated (n,),
    info); an ended episode restarts in the same step, its last observation in
    ``info["final_observation"]``."""

    def __init__(self, num_envs):
        super().__init__(num_envs)
        unbounded = np.float32(np.inf)
        self.single_observation_space = to_gymnasium(
            Box(-unbounded, unbounded, (4,), np.float32))
        self.single_action_space = to_gymnasium(Discrete(2))
        self.observation_space = to_gymnasium(
            Box(-unbounded, unbounded, (num_envs, 4), np.float32))
        self.action_space = to_gymnasium(MultiDiscrete([2] * num_envs))

    def reset(self, *, seed=None, options=None):
        return _core.CartPoleVec.reset(self, seed)

    def close(self):
        pass


class VectorEnv(_core.EnvVec):
    """n copies of any env of ``ENV_IDS`` (python/env_vec.hpp), with CartPoleVectorEnv's calling
    convention: ``step(actions)`` takes (n,) integers (discrete) or (n, action_dim) floats
    (continuous) and returns (obs (n, obs_dim) float32, rewards (n,), terminated (n,),
    truncated (n,), info)."""

    def __init__(self, name, num_envs):
        super().__init__(name, num_envs)
        single = Env(name)
        self.single_observation_space = single.observation_space
        self.single_action_space = single.action_space
        unbounded = np.float32(np.inf)
        self.observation_space = to_gymnasium(
            Box(-unbounded, unbounded, (num_envs, self.obs_dim), np.float32))
        if self.discrete:
            self.action_space = to_gymnasium(MultiDiscrete([self.action_count] * num_envs))
        else:
            self.action_space = to_gymnasium(
                Box(single.action_low, single.action_high, (num_envs, self.action_count),
                    np.float64))

    def reset(self, *, seed=None, options=None):
        return _core.EnvVec.reset(self, seed)

    def close(self):
        pass


def make(name, reward_noise=False, reward_noise_scale=0.1):
    """The environment registered as ``name`` (``ENV_IDS``); ValueError for an unknown one."""
    return Env(name, reward_noise, reward_noise_scale)


def make_vec(name, num_envs):
    """``num_envs`` copies of ``name`` stepped in C++ in one call: CartPole-v1 by its own batch
    loop (CartPoleVectorEnv), every other env of ``ENV_IDS`` by VectorEnv."""
    if name == "CartPole-v1":
        return CartPoleVectorEnv(num_envs)
    return VectorEnv(name, num_envs)


def register_gymnasium():
    """Registers every env with Gymnasium as ``bnl_swarm/<id>`` when gymnasium is importable;
    returns the ids registered (none without gymnasium)."""
    try:
        import gymnasium
    except ImportError:
        return []
    ids = []
    for env_id in ENV_IDS:
        full = f"bnl_swarm/{env_id}"
        if full not in gymnasium.registry:
            gymnasium.register(id=full, entry_point=f"{__name__}:make",
                               kwargs={"name": env_id}, disable_env_checker=True)
        ids.append(full)
    return ids
