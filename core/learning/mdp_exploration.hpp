#pragma once
/// How an MDP actor chooses its action (paper §V-B): a closed set of rules over the BNL model
/// of one network: its C51 head gives the value estimate mu_a(x) = E[Z(x, a)] and the return
/// distribution, and the per-action Bayesian linear regression on its last hidden layer gives the
/// epistemic uncertainty zeta_a(x) around that estimate.
///
///  - MdpInformationDirected (BNL-IDS): argmin_a Delta_a^p / I_a with the regret bounds of
///    Eq. 9-10 from mu_a and zeta_a, and the information gain Eq. 11 with the intrinsic variance
///    of Eq. 12 taken from the C51 distribution.
///  - MdpThompson (BNL-TS, after BDQN, Azizzadenesheli et al. 2018): argmax_a mu_a(x) +
///    (w_a - E[w_a])' phi(x) with w_a drawn from action a's posterior, i.e. a draw of the value
///    with the posterior's spread around the estimate, redrawn every `resample_interval`
///    decisions (every decision by default).
///  - MdpEpsilonGreedy (DQN reference): argmax_a mu_a with a uniformly random action with
///    probability epsilon, annealed linearly with the learner's transition count.
///  - MdpGreedy: argmax_a mu_a, no exploration (evaluation).
///
/// Decision (docs/architecture.md, "BNL for MDPs"): the value estimate is the C51 mean, not the
/// posterior mean w_a' phi. The posterior mean starts at the prior's 0, and for a rarely taken
/// action it stays near 0, which is far above the formation task's values (about -0.3): greedy
/// and IDS decisions on it chased exactly the actions with the least data. Measured on the
/// formation (1500 episodes, opposite pattern): IDS on posterior means reached 45 % training
/// success, IDS on C51 means 92 %. The posteriors keep their role as the source of epistemic
/// uncertainty, which is what IDS and Thompson sampling need from them.

#include <Eigen/Core>
#include <cstdint>
#include <variant>

#include "core/learning/ids.hpp"
#include "core/learning/mdp_exploration_defaults.hpp"

namespace swarm::core::learning {

struct MdpInformationDirected {
  /// lambda, regret exponent p, information offset and the scale of zeta^2 of Eq. 9-11; the
  /// noise variance of Eq. 11 is Eq. 12's, not the posterior's.
  InformationDirected ids{.lambda = kMdpIdsLambda,
                          .regret_exponent = kMdpIdsRegretExponent,
                          .scale = kMdpIdsScale};
  /// Floor of the Eq. 12 intrinsic variance (> 0). Eq. 12 subtracts the epistemic variance from
  /// the normalised C51 variance and can reach zero or go negative; Nikolov et al. 2019 floor
  /// the normalised return variance at 0.25, and so does this default (DESIGN.md §6).
  double intrinsic_floor{0.25};
};

/// BNL-TS = BDQN (Azizzadenesheli et al. 2018): a fresh draw of every posterior every
/// `resample_interval` decisions.
struct MdpThompson {
  /// Decisions between fresh weight draws (>= 0): 1 draws at every decision; 0 draws once per
  /// episode (and at every install of a new model), a fixed policy for the episode.
  int resample_interval{kMdpThompsonInterval};
  /// The covariance the draws use (bayes_linreg.hpp): kUnit draws w ~ N(mu, Lambda^-1),
  /// kNoiseScaled also draws sigma^2 ~ IG(a, b).
  math::PosteriorScale scale{kMdpThompsonScale};
};

struct MdpEpsilonGreedy {
  double epsilon_start{1.0};  ///< in [0, 1]
  double epsilon_end{0.01};   ///< in [0, 1]
  /// Learner transitions over which epsilon goes linearly from start to end (>= 1).
  std::int64_t anneal_transitions{10000};
};

struct MdpGreedy {};

using MdpExploration = std::variant<MdpInformationDirected, MdpThompson, MdpEpsilonGreedy, MdpGreedy>;

/// Throws std::invalid_argument if a parameter is out of its documented range.
void Validate(const MdpExploration& rule);

/// Whether the rule needs per-action posteriors (IDS and Thompson).
bool NeedsPosteriors(const MdpExploration& rule);

/// epsilon after `transitions` learner transitions (linear anneal, then constant).
double EpsilonAt(const MdpEpsilonGreedy& rule, std::int64_t transitions);

/// Eq. 12 with its floor: sigma2_a = max(floor, Var(Z_a) / mean_a' Var(Z_a') - zeta2_a), all
/// |A| x 1. If every Var(Z_a) is 0 the normalised variance is taken as 1 (no information about
/// relative noise). sigma2 is resized.
void IntrinsicVariance(const Eigen::Ref<const Eigen::VectorXd>& distribution_variance,
                       const Eigen::Ref<const Eigen::VectorXd>& zeta2, double floor,
                       Eigen::VectorXd* sigma2);

}  // namespace swarm::core::learning
