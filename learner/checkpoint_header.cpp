#include "learner/checkpoint_header.hpp"

#include "core/formation/learning_setup.hpp"
#include "core/formation/observation.hpp"

namespace swarm::learner {

CheckpointHeader MakeHeader(const core::config::RunConfig& c, std::int64_t episodes) {
  const core::config::LearningConfig& l = c.learning;
  CheckpointHeader h;
  h.policy = core::config::PolicyKindName(c.run.policy);
  h.sharing = core::config::ModelSharingName(l.sharing);
  h.models = core::formation::NumModels(l, c.scenario);
  h.observation_bodies = l.observation_bodies;
  h.sensing_range_m = l.sensing_range_m;
  h.observation_horizon_s = l.observation_horizon_s;
  h.obs_dim = core::formation::ObservationSize(core::formation::MakeObservationConfig(l));
  h.speed_deltas_mps = c.scenario.actions.speed_deltas_mps;
  h.heading_deltas_rad = c.scenario.actions.heading_deltas_rad;
  h.episodes = episodes;
  h.seed = c.run.seed;
  h.scenario = c.scenario.name;
  // A filter that is off is recorded as the default one, so its unused settings never make two
  // checkpoints of one run differ.
  if (l.threat_gate.enabled) h.threat_gate = l.threat_gate;
  if (l.safety_shield.enabled) h.safety_shield = l.safety_shield;
  h.training = TrainingSettings{.hidden_sizes = l.hidden_sizes,
                                .atoms = l.atoms,
                                .v_min = l.v_min,
                                .v_max = l.v_max,
                                .discount = l.discount,
                                .n_step = l.n_step,
                                .prior_lambda = l.prior_lambda,
                                .prior_a0 = l.prior_a0,
                                .prior_b0 = l.prior_b0,
                                .replay_capacity = l.replay_capacity};
  return h;
}

}  // namespace swarm::learner
