// Bootstrap masks: the weight distributions (Bernoulli(p), Poisson(1)) and independence across
// members.
#include "core/learning/bootstrap_mask.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm::core::learning {
namespace {

constexpr int kDraws = 20000;

// Per-member draws: K x kDraws weights.
Eigen::MatrixXf DrawMany(const BootstrapConfig& config, std::uint64_t seed) {
  math::Rng rng(seed);
  Eigen::MatrixXf w(config.num_models, kDraws);
  Eigen::VectorXf mask;
  for (int i = 0; i < kDraws; ++i) {
    DrawBootstrapMask(config, rng, &mask);
    w.col(i) = mask;
  }
  return w;
}

TEST(BootstrapMask, BernoulliWeightsAreZeroOrOneWithTheRightRateAndIndependentAcrossMembers) {
  const BootstrapConfig config{10, BootstrapMask::kBernoulli, 0.3};
  const Eigen::MatrixXf w = DrawMany(config, 1);
  EXPECT_TRUE(((w.array() == 0.0f) || (w.array() == 1.0f)).all());
  // Overall rate: 200000 draws, sd sqrt(0.21 / 2e5) = 0.001.
  EXPECT_NEAR(w.mean(), 0.3, 0.005);
  // Every member on its own (sd 0.0032 each).
  for (int k = 0; k < config.num_models; ++k) EXPECT_NEAR(w.row(k).mean(), 0.3, 0.015) << k;
  // Members are independent: P(both include) = p^2.
  const double both = (w.row(0).array() * w.row(1).array()).mean();
  EXPECT_NEAR(both, 0.09, 0.01);
}

TEST(BootstrapMask, PoissonWeightsHaveMeanAndVarianceOneAndZeroWithProbabilityOneOverE) {
  const BootstrapConfig config{4, BootstrapMask::kPoisson, 0.5};
  const Eigen::MatrixXf w = DrawMany(config, 2);
  EXPECT_TRUE((w.array() >= 0.0f).all());
  EXPECT_TRUE((w.array() == w.array().round()).all());
  const double mean = w.mean();
  const double variance = (w.array() - static_cast<float>(mean)).square().mean();
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(variance, 1.0, 0.04);
  EXPECT_NEAR((w.array() == 0.0f).cast<double>().mean(), std::exp(-1.0), 0.01);
  EXPECT_GT(w.maxCoeff(), 3.0f);  // the bootstrap repeats some observations
}

TEST(BootstrapMask, ProbabilityOneIncludesEverythingAndTheSeedFixesTheMasks) {
  const Eigen::MatrixXf all = DrawMany({3, BootstrapMask::kBernoulli, 1.0}, 3);
  EXPECT_TRUE((all.array() == 1.0f).all());
  const BootstrapConfig config{5, BootstrapMask::kBernoulli, 0.5};
  EXPECT_EQ(DrawMany(config, 4), DrawMany(config, 4));
  EXPECT_NE(DrawMany(config, 4), DrawMany(config, 5));
}

TEST(BootstrapMask, RejectsBadConfigs) {
  EXPECT_THROW(Validate(BootstrapConfig{0, BootstrapMask::kBernoulli, 0.5}), std::invalid_argument);
  EXPECT_THROW(Validate(BootstrapConfig{3, BootstrapMask::kBernoulli, 0.0}), std::invalid_argument);
  EXPECT_THROW(Validate(BootstrapConfig{3, BootstrapMask::kBernoulli, 1.5}), std::invalid_argument);
  EXPECT_NO_THROW(Validate(BootstrapConfig{3, BootstrapMask::kPoisson, 1.0}));
}

}  // namespace
}  // namespace swarm::core::learning
