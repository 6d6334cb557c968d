#pragma once
/// Random draws built on the project's Rng (rng.hpp) that the standard library does not offer
/// directly. All functions take the engine explicitly (STYLE.md principle 7).

#include <Eigen/Core>
#include <cstdint>

#include "core/math/rng.hpp"

namespace swarm::core::math {

/// u in [0, 1) from 64 random bits: their top 53 bits scaled by 2^-53 (every double of that grid
/// equally likely). The one rule by which a uniform is made from bits (SampleUniform, and draws
/// taken straight from a DeriveSeed value).
inline double UnitUniformFromBits(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// One draw of U[lo, hi) (requires lo < hi): lo + (hi - lo) u, with u = UnitUniformFromBits of
/// one engine output. Consumes exactly one engine output.
double SampleUniform(double lo, double hi, Rng& rng);

/// One draw of sigma^2 ~ InverseGamma(shape a, scale b), density
/// p(s) = b^a / Gamma(a) s^(-a-1) exp(-b/s); drawn as 1 / Gamma(shape a, rate b).
/// Mean b/(a-1) for a > 1. Requires a > 0 and b > 0 (throws std::invalid_argument otherwise).
double SampleInverseGamma(double a, double b, Rng& rng);

/// Fills z (any length) with independent standard normal draws. No allocation.
void FillStandardNormal(Rng& rng, Eigen::Ref<Eigen::VectorXd> z);

}  // namespace swarm::core::math
