#include "core/math/information_gain.hpp"

#include <cmath>
#include <stdexcept>

namespace swarm::core::math {

double GaussianInformationGain(double zeta2, double sigma2) {
  // The negated comparisons also reject NaN.
  if (!(zeta2 >= 0.0) || !(sigma2 > 0.0)) {
    throw std::invalid_argument("GaussianInformationGain: needs zeta2 >= 0 and sigma2 > 0");
  }
  return 0.5 * std::log1p(zeta2 / sigma2);
}

double IdsInformationGain(double zeta2, double rho2, double offset) {
  if (!(zeta2 >= 0.0) || !(rho2 > 0.0) || !(offset >= 0.0)) {
    throw std::invalid_argument("IdsInformationGain: needs zeta2 >= 0, rho2 > 0, offset >= 0");
  }
  return std::log1p(zeta2 / rho2) + offset;
}

}  // namespace swarm::core::math
