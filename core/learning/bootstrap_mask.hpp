#pragma once
/// Bootstrap masks of an ensemble (Osband et al. 2016, "Deep Exploration via Bootstrapped DQN",
/// §3): every observation carries one weight per member, drawn once when it arrives, and member
/// k trains on it with that weight only. A weight of 0 keeps the observation out of member k's
/// data, so the members see different resamples and disagree where data is scarce.
/// Used by the bandit ensemble (bootstrap_agent.hpp) and the bootstrapped MDP learner
/// (bootstrapped_q_learner.hpp).

#include <Eigen/Core>

#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// How an observation is shared among the members.
enum class BootstrapMask {
  /// Member k sees the observation with probability `probability` (weight 1, else 0).
  kBernoulli,
  /// Member k sees it c ~ Poisson(1) times (weight c), the online approximation of the
  /// classical bootstrap (Oza & Russell 2001).
  kPoisson,
};

struct BootstrapConfig {
  /// Ensemble size K (>= 1).
  int num_models{5};
  BootstrapMask mask{BootstrapMask::kBernoulli};
  /// Inclusion probability of the Bernoulli mask, in (0, 1].
  double probability{0.5};
};

/// Throws std::invalid_argument if a field is out of range.
void Validate(const BootstrapConfig& config);

/// One member's weight of one observation: 0/1 (Bernoulli) or a count >= 0 (Poisson(1)).
int DrawBootstrapWeight(const BootstrapConfig& config, math::Rng& rng);

/// The weights of all K members for one observation, member 0 first, into *weights (resized to
/// K; no allocation once sized).
void DrawBootstrapMask(const BootstrapConfig& config, math::Rng& rng, Eigen::VectorXf* weights);

}  // namespace swarm::core::learning
