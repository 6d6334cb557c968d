// The reward-noise wrapper (paper §VII-B): r + eps with eps ~ N(0, 0.1 |r|). The sample mean and
// variance over many draws match r and 0.1 |r| within five standard errors of the sample size.
#include "core/envs/reward_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swarm::core::envs {
namespace {

TEST(RewardNoiseTest, MeanAndVarianceMatchTheHeteroscedasticModel) {
  constexpr int kDraws = 200000;
  math::Rng rng(11);
  for (double r : {2.0, -3.0, 0.25, 100.0}) {
    double sum = 0.0;
    double sum_sq = 0.0;
    for (int k = 0; k < kDraws; ++k) {
      const double e = NoisyReward(r, kPaperRewardNoiseScale, rng) - r;
      sum += e;
      sum_sq += e * e;
    }
    const double variance = kPaperRewardNoiseScale * std::abs(r);
    const double mean = sum / kDraws;
    const double sample_variance = (sum_sq - kDraws * mean * mean) / (kDraws - 1);
    // Standard errors: of the mean sqrt(var / n); of a Gaussian sample variance
    // var sqrt(2 / (n - 1)).
    EXPECT_NEAR(mean, 0.0, 5.0 * std::sqrt(variance / kDraws)) << r;
    EXPECT_NEAR(sample_variance, variance, 5.0 * variance * std::sqrt(2.0 / (kDraws - 1))) << r;
  }
}

TEST(RewardNoiseTest, AZeroRewardStaysZeroAndStillAdvancesTheStream) {
  math::Rng a(3);
  math::Rng b(3);
  EXPECT_EQ(NoisyReward(0.0, kPaperRewardNoiseScale, a), 0.0);
  NoisyReward(1.0, kPaperRewardNoiseScale, b);
  // Both streams drew one normal: the next draws agree.
  EXPECT_EQ(NoisyReward(1.0, kPaperRewardNoiseScale, a), NoisyReward(1.0, kPaperRewardNoiseScale, b));
}

TEST(RewardNoiseTest, TheSameSeedGivesTheSameNoiseAndScaleZeroGivesNone) {
  math::Rng a(5);
  math::Rng b(5);
  std::vector<double> x, y;
  for (int k = 0; k < 100; ++k) {
    x.push_back(NoisyReward(1.5, kPaperRewardNoiseScale, a));
    y.push_back(NoisyReward(1.5, kPaperRewardNoiseScale, b));
  }
  EXPECT_EQ(x, y);
  math::Rng c(5);
  EXPECT_EQ(NoisyReward(-7.0, 0.0, c), -7.0);
}

}  // namespace
}  // namespace swarm::core::envs
