#include "core/learning/bootstrap_agent.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace swarm::core::learning {

BootstrapAgent::BootstrapAgent(int context_dim, int num_actions,
                               const NetworkTrainingConfig& network, int nn_update_interval,
                               const BootstrapConfig& config, math::Rng& init_rng, int reserve)
    : config_(config),
      history_(context_dim, num_actions, reserve),
      nn_update_interval_(nn_update_interval) {
  Validate(config);
  if (nn_update_interval < 1) throw std::invalid_argument("BootstrapAgent: nn_update_interval < 1");
  members_.reserve(static_cast<std::size_t>(config.num_models));
  for (int k = 0; k < config.num_models; ++k) {
    members_.emplace_back(context_dim, num_actions, network, init_rng);
  }
  pools_.resize(members_.size());
}

int BootstrapAgent::Act(const Eigen::Ref<const Eigen::VectorXf>& x, math::Rng& rng) {
  std::uniform_int_distribution<int> pick(0, config_.num_models - 1);
  members_[static_cast<std::size_t>(pick(rng))].Forward(x, &ws_);
  Eigen::Index best = 0;
  ws_.Output().col(0).maxCoeff(&best);
  return static_cast<int>(best);
}

void BootstrapAgent::Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
                             math::Rng& rng) {
  history_.Append(x, action, reward);
  const int index = history_.Size() - 1;
  for (std::vector<int>& pool : pools_) {
    const int c = DrawBootstrapWeight(config_, rng);
    pool.insert(pool.end(), static_cast<std::size_t>(c), index);
  }
  if (history_.Size() % nn_update_interval_ != 0) return;
  for (std::size_t k = 0; k < members_.size(); ++k) {
    // A member with an empty resample keeps its parameters (Train on an empty pool would mean
    // "all data", which is not its bootstrap sample).
    if (pools_[k].empty()) continue;
    nonfinite_steps_ += members_[k].Train(history_, pools_[k], rng).nonfinite_steps;
  }
}

AgentDiagnostics BootstrapAgent::Diagnostics() const {
  AgentDiagnostics d{0, members_.front().FeatureDim(), nonfinite_steps_};
  for (const RewardNetwork& m : members_) {
    d.dead_units = std::max(d.dead_units, DeadFeatureUnits(m, history_));
  }
  return d;
}

}  // namespace swarm::core::learning
