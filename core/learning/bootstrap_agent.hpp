#pragma once
/// Boot-TS (paper §VII-A; Osband et al. 2016): an ensemble of K reward networks, each trained on
/// its own bootstrap resample of the data; each decision samples one member uniformly and plays
/// its greedy action, an approximate Thompson sample.

#include <Eigen/Core>
#include <vector>

#include "core/learning/agent_diagnostics.hpp"
#include "core/learning/bandit_history.hpp"
#include "core/learning/bootstrap_mask.hpp"
#include "core/learning/reward_network.hpp"
#include "core/math/mlp.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

class BootstrapAgent {
 public:
  /// Members are initialised one after another from init_rng.
  BootstrapAgent(int context_dim, int num_actions, const NetworkTrainingConfig& network,
                 int nn_update_interval, const BootstrapConfig& config, math::Rng& init_rng,
                 int reserve = 0);

  int Act(const Eigen::Ref<const Eigen::VectorXf>& x, math::Rng& rng);
  /// Draws this observation's mask for every member; every nn_update_interval observations
  /// retrains every member on its own resample.
  void Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
               math::Rng& rng);
  AgentDiagnostics Diagnostics() const;

 private:
  BootstrapConfig config_;
  std::vector<RewardNetwork> members_;
  std::vector<std::vector<int>> pools_;  // per member: history indices, repeated by multiplicity
  BanditHistory history_;
  int nn_update_interval_;
  int nonfinite_steps_{0};
  math::MlpWorkspace<float> ws_;
};

}  // namespace swarm::core::learning
