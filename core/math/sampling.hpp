#pragma once
/// Random draws built on the project's Rng (rng.hpp) that the standard library does not offer
/// directly. All functions take the engine explicitly (STYLE.md principle 7).

#include <Eigen/Core>

#include "core/math/rng.hpp"

namespace swarm::core::math {

/// One draw of U[lo, hi) (requires lo < hi): lo + (hi - lo) u, with u the top 53 bits of one
/// engine output scaled to [0, 1). Consumes exactly one engine output.
double SampleUniform(double lo, double hi, Rng& rng);

/// One draw of sigma^2 ~ InverseGamma(shape a, scale b), density
/// p(s) = b^a / Gamma(a) s^(-a-1) exp(-b/s); drawn as 1 / Gamma(shape a, rate b).
/// Mean b/(a-1) for a > 1. Requires a > 0 and b > 0 (throws std::invalid_argument otherwise).
double SampleInverseGamma(double a, double b, Rng& rng);

/// Fills z (any length) with independent standard normal draws. No allocation.
void FillStandardNormal(Rng& rng, Eigen::Ref<Eigen::VectorXd> z);

}  // namespace swarm::core::math
