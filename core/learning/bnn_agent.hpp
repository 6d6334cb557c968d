#pragma once
/// BNN-TS (paper §VII-A; Blundell et al. 2015): a Bayes-by-Backprop network, retrained every
/// nn_update_interval observations; each decision draws one weight sample from the variational
/// posterior and plays that network's greedy action (Thompson sampling).

#include <Eigen/Core>

#include "core/learning/agent_diagnostics.hpp"
#include "core/learning/bandit_history.hpp"
#include "core/learning/bayes_by_backprop.hpp"
#include "core/learning/reward_network.hpp"
#include "core/math/mlp.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

class BnnAgent {
 public:
  BnnAgent(int context_dim, int num_actions, const NetworkTrainingConfig& network,
           int nn_update_interval, const BayesByBackpropConfig& config, math::Rng& init_rng,
           int reserve = 0);

  int Act(const Eigen::Ref<const Eigen::VectorXf>& x, math::Rng& rng);
  void Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
               math::Rng& rng);
  /// Dead units are counted on the posterior-mean network.
  AgentDiagnostics Diagnostics() const;

 private:
  BayesByBackpropNet net_;
  math::Mlp<float> draw_;  // the weight sample of the current decision
  BanditHistory history_;
  int nn_update_interval_;
  int nonfinite_steps_{0};
  math::MlpWorkspace<float> ws_;
};

}  // namespace swarm::core::learning
