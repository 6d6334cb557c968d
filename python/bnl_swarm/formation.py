"""The formation task with PettingZoo's Parallel API shape (python/formation_env.hpp).

    env = bnl_swarm.FormationEnv("configs/scenarios/formation_side.yaml")
    observations, infos = env.reset(seed=7)
    while env.agents:
        actions = {a: env.action_space(a).sample() for a in env.agents}
        observations, rewards, terminations, truncations, infos = env.step(actions)

An action is the index of a correction [dv, dpsi] in the scenario's action set
(``env.corrections[a]``), a raw correction ``[dv, dpsi]`` (m/s, rad), or None: the run's own
policy decides (with ``checkpoint=``, the frozen learned policy exactly as ``swarm eval`` runs
it). ``record=DIR`` writes trajectories.csv and episodes.csv with the in-process runner's writer.
"""

import numpy as np

from . import _core
from .spaces import Box, Discrete, to_gymnasium


class FormationEnv(_core.FormationEnv):
    metadata = {"render_modes": [], "name": "bnl_swarm_formation_v0", "is_parallelizable": True}
    render_mode = None

    def __init__(self, config, checkpoint=None, record=None):
        super().__init__(str(config), None if checkpoint is None else str(checkpoint),
                         None if record is None else str(record))
        unbounded = np.float32(np.inf)
        self._observation_space = to_gymnasium(
            Box(-unbounded, unbounded, (self.observation_size,), np.float32))
        self._action_space = to_gymnasium(Discrete(self.num_actions))
        self.observation_spaces = {a: self._observation_space for a in self.possible_agents}
        self.action_spaces = {a: self._action_space for a in self.possible_agents}

    def reset(self, seed=None, options=None):
        """(observations, infos). seed: a new world from that seed (episode
        ``options["episode"]``, default 0); none: the next episode of the current seed."""
        episode = None if options is None else options.get("episode")
        return _core.FormationEnv.reset(self, seed, episode)

    def observation_space(self, agent):
        return self.observation_spaces[agent]

    def action_space(self, agent):
        return self.action_spaces[agent]

    @property
    def max_num_agents(self):
        return self.num_robots

    @property
    def num_agents(self):
        return len(self.agents)

    def close(self):
        pass
