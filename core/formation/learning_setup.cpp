#include "core/formation/learning_setup.hpp"

#include <stdexcept>
#include <string>

namespace swarm::core::formation {
namespace {

void RequireLearned(config::PolicyKind kind) {
  if (!config::IsLearned(kind)) {
    throw std::invalid_argument("policy '" + std::string(config::PolicyKindName(kind)) +
                                "' does not learn");
  }
}

}  // namespace

ObservationConfig MakeObservationConfig(const config::LearningConfig& l) {
  return {l.observation_bodies, l.sensing_range_m, l.observation_horizon_s};
}

learning::QLearnerConfig MakeQLearnerConfig(config::PolicyKind kind,
                                            const config::LearningConfig& l) {
  RequireLearned(kind);
  learning::QLearnerConfig c;
  c.network.hidden_sizes = l.hidden_sizes;
  c.network.support = {l.atoms, l.v_min, l.v_max};
  c.discount = l.discount;
  c.batch_size = l.batch_size;
  c.replay_capacity = l.replay_capacity;
  c.lr = math::ExponentialDecayLr{l.lr_start, l.lr_end, l.lr_decay_steps};
  c.max_grad_norm = l.max_grad_norm;
  c.bayesian = kind != config::PolicyKind::kDqn;
  c.prior = {1, l.prior_lambda, l.prior_a0, l.prior_b0};
  c.refit_samples = l.refit_samples;
  c.refit_threads = l.refit_threads;
  return c;
}

learning::MdpExploration MakeExploration(config::PolicyKind kind, const config::LearningConfig& l) {
  RequireLearned(kind);
  switch (kind) {
    case config::PolicyKind::kBnlIds: {
      learning::MdpInformationDirected ids;
      ids.ids.lambda = l.ids_lambda;
      ids.ids.regret_exponent = l.ids_regret_exponent;
      ids.ids.scale = l.ids_scale;
      ids.intrinsic_floor = l.ids_intrinsic_floor;
      return ids;
    }
    case config::PolicyKind::kBnlTs:
      return learning::MdpThompson{l.thompson_resample_interval, l.thompson_scale};
    default:
      return learning::MdpEpsilonGreedy{l.epsilon_start, l.epsilon_end,
                                        l.epsilon_anneal_transitions};
  }
}

learning::MdpGreedy MakeEvaluationRule(config::PolicyKind kind) {
  RequireLearned(kind);
  return learning::MdpGreedy{};
}

std::uint32_t RequiredVersion(const config::LearningConfig& l, int episode) {
  return static_cast<std::uint32_t>(episode / l.publish_every_episodes);
}

int NumModels(const config::LearningConfig& l, const config::ScenarioConfig& scenario) {
  return l.sharing == config::ModelSharing::kShared ? 1 : config::RobotCount(scenario);
}

int ModelOf(const config::LearningConfig& l, int robot_id) {
  return l.sharing == config::ModelSharing::kShared ? 0 : robot_id;
}

}  // namespace swarm::core::formation
