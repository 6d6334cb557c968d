#pragma once
/// Information gain of observing one more value at a feature vector (paper Eq. 8 / Eq. 11 and
/// the IDS variant of Nikolov et al. 2019). Pure functions of the two variances; the caller
/// chooses which epistemic variance (BayesLinReg::Predict with its PosteriorScale) and which noise
/// variance (NoiseVariance(), a sampled sigma^2, or the C51 estimate of Eq. 12) to feed in.

namespace swarm::core::math {

/// Eq. 8 / 11: I = 0.5 * log(1 + zeta2 / sigma2), in nats.
/// zeta2 >= 0 (epistemic variance), sigma2 > 0 (noise variance; floor it before calling, see
/// DESIGN.md §6). Throws std::invalid_argument if sigma2 <= 0, zeta2 < 0 or either is NaN.
double GaussianInformationGain(double zeta2, double sigma2);

/// Nikolov et al. 2019 (DESIGN.md §7): I = log(1 + zeta2 / rho2) + offset, with the default
/// offset 1e-5 keeping I > 0 so the regret-information ratio stays finite.
/// zeta2 >= 0, rho2 > 0, offset >= 0. Throws std::invalid_argument otherwise.
double IdsInformationGain(double zeta2, double rho2, double offset = 1e-5);

}  // namespace swarm::core::math
