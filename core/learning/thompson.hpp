#pragma once
/// Thompson sampling over one Normal-Inverse-Gamma posterior per action (paper §VII-A "BNL-TS").

#include <Eigen/Core>
#include <span>

#include "core/learning/decision_workspace.hpp"
#include "core/math/bayes_linreg.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// Thompson sampling has no parameters: each decision draws (sigma_a^2, w_a) from every action's
/// posterior and plays the action whose sampled value w_a' phi is largest.
struct Thompson {};

/// Draws one value per action, w_a' phi with (sigma_a^2, w_a) ~ NIG posterior of arm a
/// (BayesLinReg::SampleValue), and returns the argmax (lowest index on ties). The chosen action
/// is therefore a draw from the posterior probability that it is optimal. O(|A| d^2) plus d
/// normal and one gamma draw per action; no allocation once `ws` is sized.
int SelectThompson(const Thompson& rule, std::span<const math::BayesLinReg> arms,
                   const Eigen::Ref<const Eigen::VectorXd>& phi, math::Rng& rng,
                   DecisionWorkspace* ws);

}  // namespace swarm::core::learning
