#include "core/math/grad_clip.hpp"

#include <cmath>
#include <stdexcept>

namespace swarm::core::math {

template <typename Scalar>
double ClipByGlobalNorm(Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> grad,
                        double max_norm) {
  if (!(std::isfinite(max_norm) && max_norm > 0.0)) {
    throw std::invalid_argument("ClipByGlobalNorm: max_norm must be finite and > 0");
  }
  // The norm is accumulated in double: float sums over ~10^4 squares lose digits.
  const double norm = std::sqrt(grad.template cast<double>().squaredNorm());
  if (std::isfinite(norm) && norm > max_norm) grad *= Scalar(max_norm / norm);
  return norm;
}

template double ClipByGlobalNorm<float>(Eigen::Ref<Eigen::VectorXf>, double);
template double ClipByGlobalNorm<double>(Eigen::Ref<Eigen::VectorXd>, double);

}  // namespace swarm::core::math
