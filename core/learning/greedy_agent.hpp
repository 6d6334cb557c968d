#pragma once
/// The greedy neural-network baseline: one RewardNetwork, retrained every nn_update_interval
/// observations, and the action with the largest predicted reward (epsilon-greedy, default
/// epsilon 0).

#include <Eigen/Core>

#include "core/learning/agent_diagnostics.hpp"
#include "core/learning/bandit_history.hpp"
#include "core/learning/epsilon_greedy.hpp"
#include "core/learning/reward_network.hpp"
#include "core/math/mlp.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

class GreedyAgent {
 public:
  /// nn_update_interval >= 1. Throws std::invalid_argument on bad config.
  GreedyAgent(int context_dim, int num_actions, const NetworkTrainingConfig& network,
              int nn_update_interval, const EpsilonGreedy& rule, math::Rng& init_rng,
              int reserve = 0);

  int Act(const Eigen::Ref<const Eigen::VectorXf>& x, math::Rng& rng);
  void Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
               math::Rng& rng);
  AgentDiagnostics Diagnostics() const;

 private:
  RewardNetwork network_;
  BanditHistory history_;
  int nn_update_interval_;
  EpsilonGreedy rule_;
  int nonfinite_steps_{0};
  math::MlpWorkspace<float> ws_;
  Eigen::VectorXd values_;
};

}  // namespace swarm::core::learning
