#include "core/learning/value_targets.hpp"

#include <cmath>

namespace swarm::core::learning {

double BootstrapDiscount(double gamma, int steps, bool terminal) {
  return terminal ? 0.0 : std::pow(gamma, steps);
}

int GreedyIndex(const Eigen::Ref<const Eigen::VectorXd>& values) {
  // A strict comparison keeps the first of equal values; Eigen's maxCoeff(&index) does not
  // document which one it returns.
  Eigen::Index best = 0;
  for (Eigen::Index a = 1; a < values.size(); ++a) {
    if (values[a] > values[best]) best = a;
  }
  return static_cast<int>(best);
}

double MeanBellmanTarget(double reward, double bootstrap_discount,
                         const Eigen::Ref<const Eigen::VectorXd>& next_values) {
  return reward + bootstrap_discount * next_values.maxCoeff();
}

float C51Loss(const math::CategoricalSupport& support, double reward, double bootstrap_discount,
              const Eigen::Ref<const Eigen::VectorXf>& p_next,
              const Eigen::Ref<const Eigen::VectorXf>& logits, Eigen::VectorXf* target,
              Eigen::VectorXf* grad) {
  // Eq. 5: m = Phi(r + gamma^n Z(x', a')); Eq. 6: -sum_i m_i log p_i and p - m.
  math::ProjectBellmanTarget(support, reward, bootstrap_discount, p_next, target);
  return math::SoftmaxCrossEntropy(logits, *target, grad);
}

}  // namespace swarm::core::learning
