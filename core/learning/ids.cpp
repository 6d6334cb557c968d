#include "core/learning/ids.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/math/information_gain.hpp"

namespace swarm::core::learning {

void Validate(const InformationDirected& ids) {
  if (!std::isfinite(ids.lambda) || ids.lambda < 0.0) {
    throw std::invalid_argument("InformationDirected: lambda must be finite and >= 0");
  }
  if (!std::isfinite(ids.regret_exponent) || ids.regret_exponent <= 0.0) {
    throw std::invalid_argument("InformationDirected: regret_exponent must be finite and > 0");
  }
  if (!std::isfinite(ids.info_offset) || ids.info_offset < 0.0) {
    throw std::invalid_argument("InformationDirected: info_offset must be finite and >= 0");
  }
  if (!std::isfinite(ids.sigma2_floor) || ids.sigma2_floor <= 0.0) {
    throw std::invalid_argument("InformationDirected: sigma2_floor must be finite and > 0");
  }
}

int IdsDecide(const InformationDirected& ids, const Eigen::Ref<const Eigen::VectorXd>& mean,
              const Eigen::Ref<const Eigen::VectorXd>& zeta2,
              const Eigen::Ref<const Eigen::VectorXd>& sigma2, double* ratio) {
  const Eigen::Index n = mean.size();
  if (n < 1 || zeta2.size() != n || sigma2.size() != n) {
    throw std::invalid_argument("IdsDecide: mean, zeta2 and sigma2 must have the same size >= 1");
  }
  // Eq. 9: the largest plausible value among all actions.
  double max_upper = -std::numeric_limits<double>::infinity();
  for (Eigen::Index a = 0; a < n; ++a) {
    max_upper = std::max(max_upper, mean[a] + ids.lambda * std::sqrt(zeta2[a]));
  }
  int best = 0;
  double best_ratio = std::numeric_limits<double>::infinity();
  const bool linear = ids.regret_exponent == 1.0;
  const bool squared = ids.regret_exponent == 2.0;
  for (Eigen::Index a = 0; a < n; ++a) {
    const double lower = mean[a] - ids.lambda * std::sqrt(zeta2[a]);
    const double delta = std::max(0.0, max_upper - lower);
    const double info = math::IdsInformationGain(
        zeta2[a], std::max(sigma2[a], ids.sigma2_floor), ids.info_offset);
    // p = 1 and p = 2 without std::pow (it costs ~20 ns).
    const double regret = linear    ? delta
                          : squared ? delta * delta
                                    : std::pow(delta, ids.regret_exponent);
    const double a_ratio = regret / info;
    if (a_ratio < best_ratio) {
      best_ratio = a_ratio;
      best = static_cast<int>(a);
    }
  }
  if (ratio != nullptr) *ratio = best_ratio;
  return best;
}

int SelectIds(const InformationDirected& ids, std::span<const math::BayesLinReg> arms,
              const Eigen::Ref<const Eigen::VectorXd>& phi, DecisionWorkspace* ws) {
  const auto n = static_cast<Eigen::Index>(arms.size());
  if (n < 1) throw std::invalid_argument("SelectIds: no arms");
  math::BayesLinReg::PredictEach(arms, phi, ids.scale, &ws->mean, &ws->zeta2, &ws->solves);
  ws->sigma2.resize(n);
  for (Eigen::Index a = 0; a < n; ++a) {
    ws->sigma2[a] = arms[static_cast<std::size_t>(a)].NoiseVariance();
  }
  return IdsDecide(ids, ws->mean, ws->zeta2, ws->sigma2);
}

}  // namespace swarm::core::learning
