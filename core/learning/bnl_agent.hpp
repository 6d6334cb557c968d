#pragma once
/// BNL-IDS and BNL-TS (paper §V-A, §VII-A): a BnlModel plus an exploration rule over its
/// per-action posteriors.

#include <Eigen/Core>

#include "core/learning/agent_diagnostics.hpp"
#include "core/learning/bnl_model.hpp"
#include "core/learning/decision_workspace.hpp"
#include "core/learning/exploration.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

class BnlAgent {
 public:
  /// Throws std::invalid_argument on a bad model config or exploration rule.
  BnlAgent(int context_dim, int num_actions, const BnlModelConfig& model, const Exploration& rule,
           math::Rng& init_rng, int reserve = 0);

  /// The rule's action at context x.
  int Act(const Eigen::Ref<const Eigen::VectorXf>& x, math::Rng& rng);
  /// Feeds (x, a, r) to the model (reusing the features of the last Act when x is that context).
  void Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
               math::Rng& rng);
  AgentDiagnostics Diagnostics() const;
  const BnlModel& Model() const { return model_; }

 private:
  BnlModel model_;
  Exploration rule_;
  DecisionWorkspace ws_;
  Eigen::VectorXf last_x_;
  Eigen::VectorXd last_phi_;
};

}  // namespace swarm::core::learning
