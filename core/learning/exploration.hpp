#pragma once
/// The closed set of exploration rules over per-action BLR posteriors (STYLE.md principle 10):
/// one variant type, one file per variant (ids, thompson, epsilon_greedy), one dispatch.

#include <Eigen/Core>
#include <span>
#include <variant>

#include "core/learning/decision_workspace.hpp"
#include "core/learning/epsilon_greedy.hpp"
#include "core/learning/ids.hpp"
#include "core/learning/thompson.hpp"
#include "core/math/bayes_linreg.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// An exploration rule with its parameters.
using Exploration = std::variant<InformationDirected, Thompson, EpsilonGreedy>;

/// Throws std::invalid_argument if the rule's parameters are out of range.
void Validate(const Exploration& rule);

/// The action (in [0, arms.size())) that `rule` chooses at features phi (d x 1, d = every arm's
/// Dim()). IDS consumes no random numbers; Thompson and epsilon-greedy (epsilon > 0) do.
int SelectAction(const Exploration& rule, std::span<const math::BayesLinReg> arms,
                 const Eigen::Ref<const Eigen::VectorXd>& phi, math::Rng& rng,
                 DecisionWorkspace* ws);

}  // namespace swarm::core::learning
