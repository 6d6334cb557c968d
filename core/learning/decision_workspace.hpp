#pragma once
/// Scratch buffers shared by the exploration rules so a decision allocates nothing once sized.

#include <Eigen/Core>

namespace swarm::core::learning {

/// Per-decision scratch. Every rule resizes what it needs on first use (only then allocating) and
/// overwrites the content; a caller keeps one per agent and passes it to every decision.
struct DecisionWorkspace {
  Eigen::VectorXd solve;   ///< triangular-solve buffer (d)
  Eigen::MatrixXd solves;  ///< one triangular-solve buffer per action (d x |A|)
  Eigen::VectorXd mean;    ///< per-action posterior mean mu_a(x) (|A|)
  Eigen::VectorXd zeta2;   ///< per-action epistemic variance zeta_a^2(x) (|A|)
  Eigen::VectorXd sigma2;  ///< per-action noise variance sigma_a^2(x) (|A|)
  Eigen::VectorXd value;   ///< per-action sampled value (|A|)
};

}  // namespace swarm::core::learning
