#pragma once
/// The MDP defaults of BNL-IDS and BNL-TS (mdp_exploration.hpp), in a header of their own so that
/// the swarm's config (core/config/learning_config.hpp) takes the same values without linking the
/// learning library.

#include "core/math/bayes_linreg.hpp"

namespace swarm::core::learning {

/// The MDP defaults of BNL-IDS and BNL-TS, chosen on validation seeds by the protocol of
/// docs/results/mdp.md ("Choosing the exploration settings") and shared by `bnl-bench mdp`, the
/// swarm's learning configs and the library. The bandit's InformationDirected defaults (p = 2,
/// lambda = 0.1, noise-scaled zeta^2) made IDS greedy here (DESIGN.md §6).
inline constexpr double kMdpIdsLambda = 0.1;
inline constexpr double kMdpIdsRegretExponent = 1.0;
inline constexpr math::PosteriorScale kMdpIdsScale = math::PosteriorScale::kUnit;
inline constexpr int kMdpThompsonInterval = 4;
inline constexpr math::PosteriorScale kMdpThompsonScale = math::PosteriorScale::kNoiseScaled;

}  // namespace swarm::core::learning
