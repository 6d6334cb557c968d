#include "core/math/sampling.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace swarm::core::math {

double SampleUniform(double lo, double hi, Rng& rng) {
  return lo + (hi - lo) * UnitUniformFromBits(rng());
}

double SampleInverseGamma(double a, double b, Rng& rng) {
  if (!(std::isfinite(a) && a > 0.0) || !(std::isfinite(b) && b > 0.0)) {
    throw std::invalid_argument("SampleInverseGamma: shape a and scale b must be finite and > 0");
  }
  // If g ~ Gamma(shape a, rate b) then 1/g ~ IG(a, b); std::gamma_distribution takes the scale
  // 1/b. Drawing Gamma(a, 1) and dividing b by it is the same and avoids forming 1/b.
  std::gamma_distribution<double> gamma(a, 1.0);
  return b / gamma(rng);
}

void FillStandardNormal(Rng& rng, Eigen::Ref<Eigen::VectorXd> z) {
  // One distribution object for the whole vector, so the pairwise generator's second value is
  // used rather than thrown away.
  std::normal_distribution<double> normal(0.0, 1.0);
  for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = normal(rng);
}

}  // namespace swarm::core::math
