#pragma once
/// Epsilon-greedy exploration: the greedy action on point estimates, a uniform action with
/// probability epsilon.

#include <Eigen/Core>
#include <span>

#include "core/learning/decision_workspace.hpp"
#include "core/math/bayes_linreg.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// Parameters of epsilon-greedy.
struct EpsilonGreedy {
  /// Probability of a uniformly random action, in [0, 1]. 0 is the purely greedy policy.
  double epsilon{0.0};
};

/// Throws std::invalid_argument if epsilon is not in [0, 1].
void Validate(const EpsilonGreedy& rule);

/// With probability epsilon a uniform action in [0, |A|), else argmax_a values_a (lowest index on
/// ties). values: |A| x 1, |A| >= 1. The engine is used only when epsilon > 0, so a purely greedy
/// policy consumes no random numbers.
int EpsilonGreedyChoose(const EpsilonGreedy& rule, const Eigen::Ref<const Eigen::VectorXd>& values,
                        math::Rng& rng);

/// Epsilon-greedy on the posterior means mu_a' phi of one BLR per action. O(|A| d).
int SelectEpsilonGreedy(const EpsilonGreedy& rule, std::span<const math::BayesLinReg> arms,
                        const Eigen::Ref<const Eigen::VectorXd>& phi, math::Rng& rng,
                        DecisionWorkspace* ws);

}  // namespace swarm::core::learning
