#include "core/math/sampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm::core::math {
namespace {

// IG(a, b): mean b/(a-1), variance b^2 / ((a-1)^2 (a-2)).
TEST(Sampling, InverseGammaMomentsMatch) {
  const double a = 8.0;
  const double b = 3.0;
  Rng rng(1);
  constexpr int kDraws = 200'000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int k = 0; k < kDraws; ++k) {
    const double s = SampleInverseGamma(a, b, rng);
    ASSERT_GT(s, 0.0);
    sum += s;
    sum_sq += s * s;
  }
  const double mean = sum / kDraws;
  const double var = sum_sq / kDraws - mean * mean;
  const double mean_ref = b / (a - 1.0);
  const double var_ref = b * b / ((a - 1.0) * (a - 1.0) * (a - 2.0));
  EXPECT_NEAR(mean, mean_ref, 5.0 * std::sqrt(var_ref / kDraws));
  EXPECT_NEAR(var, var_ref, 0.05 * var_ref);
  EXPECT_THROW(SampleInverseGamma(0.0, 1.0, rng), std::invalid_argument);
  EXPECT_THROW(SampleInverseGamma(1.0, -1.0, rng), std::invalid_argument);
}

TEST(Sampling, StandardNormalFillHasUnitMoments) {
  Rng rng(2);
  Eigen::VectorXd z(200'000);
  FillStandardNormal(rng, z);
  EXPECT_NEAR(z.mean(), 0.0, 5.0 / std::sqrt(200'000.0));
  EXPECT_NEAR((z.array() - z.mean()).square().mean(), 1.0, 0.02);
  Rng rng2(2);
  Eigen::VectorXd z2(200'000);
  FillStandardNormal(rng2, z2);
  EXPECT_TRUE((z.array() == z2.array()).all());
}

}  // namespace
}  // namespace swarm::core::math
