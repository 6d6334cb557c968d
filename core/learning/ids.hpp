#pragma once
/// Information-directed sampling for contextual bandits (paper §V-A, Eq. 9-11; Russo & Van Roy
/// 2014; Nikolov et al. 2019), deterministic form: pick argmin_a Delta_a(x)^p / I_a(x).

#include <Eigen/Core>
#include <span>

#include "core/learning/decision_workspace.hpp"
#include "core/math/bayes_linreg.hpp"

namespace swarm::core::learning {

/// Parameters of the IDS rule. Defaults: Nikolov et al. 2019 (DESIGN.md §7) and DESIGN.md §6.
struct InformationDirected {
  /// Confidence-interval width lambda of Eq. 10: [mu - lambda zeta, mu + lambda zeta] (>= 0).
  double lambda{0.1};
  /// Exponent p of the regret in the ratio Delta^p / I (> 0). 2 is the IDS of Russo & Van Roy;
  /// the paper's text once writes p = 1 (DESIGN.md §6).
  double regret_exponent{2.0};
  /// Offset of the information gain I = log(1 + zeta^2 / sigma^2) + offset (Nikolov et al.), which
  /// keeps the ratio finite when zeta^2 = 0 (>= 0; with 0, I can be 0 and the ratio infinite).
  double info_offset{1e-5};
  /// Floor on the noise variance sigma^2 before Eq. 11 (> 0, DESIGN.md §6). On the bandit the NIG
  /// noise estimate b/(a-1) never reaches it (b >= b0); it guards degenerate imports.
  double sigma2_floor{1e-8};
  /// Which epistemic variance zeta^2 the posteriors give (bayes_linreg.hpp). The bandit's
  /// default is the noise-scaled one, with sigma^2 = b/(a-1) (DESIGN.md §6); MDPs use Eq. 7's
  /// unit scale (mdp_exploration.hpp).
  math::PosteriorScale scale{math::PosteriorScale::kNoiseScaled};
};

/// Throws std::invalid_argument if a field is out of its documented range or not finite.
void Validate(const InformationDirected& ids);

/// The IDS kernel on precomputed per-action statistics (all |A| x 1, |A| >= 1):
///   u_a = mean_a + lambda zeta_a, l_a = mean_a - lambda zeta_a         (Eq. 10)
///   Delta_a = max_a' u_a' - l_a                                        (Eq. 9, >= 0)
///   I_a = log(1 + zeta2_a / max(sigma2_a, floor)) + offset             (Eq. 11, Nikolov form;
///                                                   math::IdsInformationGain)
/// and returns argmin_a Delta_a^p / I_a (lowest index on ties); *ratio, if not null, receives
/// the chosen action's Delta^p / I. zeta2 >= 0 and finite values expected; sizes are checked and
/// a negative or NaN variance is refused (std::invalid_argument).
int IdsDecide(const InformationDirected& ids, const Eigen::Ref<const Eigen::VectorXd>& mean,
              const Eigen::Ref<const Eigen::VectorXd>& zeta2,
              const Eigen::Ref<const Eigen::VectorXd>& sigma2, double* ratio = nullptr);

/// IDS over one BLR posterior per action at features phi (d x 1), with sigma_a^2 = b_a/(a_a-1)
/// and zeta_a^2 in ids.scale. The bandit default, noise-scaled zeta_a^2 = (b_a/(a_a-1)) phi'
/// Lambda_a^-1 phi, makes the factor cancel in I, so an arm whose rewards are exactly constant
/// does not get infinite information (DESIGN.md §6). O(|A| d^2), no allocation once `ws` is
/// sized.
int SelectIds(const InformationDirected& ids, std::span<const math::BayesLinReg> arms,
              const Eigen::Ref<const Eigen::VectorXd>& phi, DecisionWorkspace* ws);

}  // namespace swarm::core::learning
