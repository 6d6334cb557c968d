#include "core/math/grad_clip.hpp"

#include <cmath>
#include <stdexcept>

namespace swarm::core::math {
namespace {

// sum_i g_i^2 accumulated in double over kLanes interleaved partial sums, so the loop
// vectorises (one running sum waits an add latency per element: it was 11 % of a CartPole DQN
// step). Rounding differs from a sequential sum by O(n eps) relative, far below float.
template <typename Scalar>
double SquaredNormInDouble(const Scalar* g, Eigen::Index n) {
  constexpr int kLanes = 16;
  double partial[kLanes] = {};
  Eigen::Index i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    for (int lane = 0; lane < kLanes; ++lane) {
      const double v = static_cast<double>(g[i + lane]);
      partial[lane] += v * v;
    }
  }
  for (int lane = 0; i < n; ++i, ++lane) {
    const double v = static_cast<double>(g[i]);
    partial[lane] += v * v;
  }
  double sum = 0.0;
  for (double p : partial) sum += p;
  return sum;
}

}  // namespace

template <typename Scalar>
double ClipByGlobalNorm(Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> grad,
                        double max_norm) {
  if (!(std::isfinite(max_norm) && max_norm > 0.0)) {
    throw std::invalid_argument("ClipByGlobalNorm: max_norm must be finite and > 0");
  }
  // The norm is accumulated in double: float sums over ~10^4 squares lose digits.
  const double norm = std::sqrt(SquaredNormInDouble(grad.data(), grad.size()));
  if (std::isfinite(norm) && norm > max_norm) grad *= Scalar(max_norm / norm);
  return norm;
}

template double ClipByGlobalNorm<float>(Eigen::Ref<Eigen::VectorXf>, double);
template double ClipByGlobalNorm<double>(Eigen::Ref<Eigen::VectorXd>, double);

}  // namespace swarm::core::math
