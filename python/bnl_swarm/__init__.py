"""bnl-swarm from Python: the environments of docs/envs.md with Gymnasium's API shape, the
formation task with PettingZoo's Parallel API shape, the learning core (BayesLinReg, the bandit
agents, the MDP agent) and runs (``run``, ``load_run``). See the README's "From Python"."""

from ._core import BanditAgent, BayesLinReg, MdpAgent, MdpPolicy, Rng
from .envs import ENV_IDS, CartPoleVectorEnv, Env, VectorEnv, make, make_vec, register_gymnasium
from .formation import FormationEnv
from .paths import data_path, swarm_program
from .runs import Run, RunError, load_run, run
from . import spaces

__all__ = [
    "BanditAgent", "BayesLinReg", "CartPoleVectorEnv", "ENV_IDS", "Env", "FormationEnv",
    "MdpAgent", "MdpPolicy", "Rng", "Run", "RunError", "VectorEnv", "data_path", "load_run", "make",
    "make_vec", "register_gymnasium", "run", "spaces", "swarm_program",
]

# With gymnasium importable, gymnasium.make("bnl_swarm/CartPole-v1") works too.
register_gymnasium()
