#include "core/math/adam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm::core::math {
namespace {

// With bias correction the first Adam step is lr * g / (|g| + eps): lr * sign(g) per coordinate.
TEST(Adam, FirstStepIsLrTimesSign) {
  Adam<double> adam(AdamConfig{}, 3);
  Eigen::VectorXd params = Eigen::VectorXd::Zero(3);
  const Eigen::VectorXd grad = (Eigen::VectorXd(3) << 2.0, -0.5, 1e-3).finished();
  adam.Step(0.1, grad, params);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(params(i), -0.1 * grad(i) / (std::abs(grad(i)) + 1e-8), 1e-12);
  }
  EXPECT_EQ(adam.StepCount(), 1);
}

// Second step against the update rule written out by hand.
TEST(Adam, SecondStepMatchesFormula) {
  const AdamConfig c{0.8, 0.9, 1e-6};
  Adam<double> adam(c, 1);
  Eigen::VectorXd p = Eigen::VectorXd::Constant(1, 1.0);
  adam.Step(0.01, Eigen::VectorXd::Constant(1, 1.0), p);
  adam.Step(0.01, Eigen::VectorXd::Constant(1, 3.0), p);
  const double m1 = 0.2 * 1.0;
  const double v1 = 0.1 * 1.0;
  const double p1 = 1.0 - 0.01 * (m1 / 0.2) / (std::sqrt(v1 / 0.1) + 1e-6);
  const double m2 = 0.8 * m1 + 0.2 * 3.0;
  const double v2 = 0.9 * v1 + 0.1 * 9.0;
  const double p2 = p1 - 0.01 * (m2 / (1 - 0.64)) / (std::sqrt(v2 / (1 - 0.81)) + 1e-6);
  EXPECT_NEAR(p(0), p2, 1e-12);
}

TEST(Adam, MinimisesQuadraticAndResets) {
  Adam<float> adam(AdamConfig{}, 2);
  Eigen::VectorXf p = (Eigen::VectorXf(2) << 5.0f, -3.0f).finished();
  const Eigen::VectorXf target = (Eigen::VectorXf(2) << 1.0f, 2.0f).finished();
  for (int t = 0; t < 3000; ++t) {
    const Eigen::VectorXf grad = 2.0f * (p - target);
    adam.Step(0.01, grad, p);
  }
  EXPECT_LT((p - target).norm(), 1e-3f);
  adam.Reset();
  EXPECT_EQ(adam.StepCount(), 0);
}

TEST(Adam, RejectsBadInput) {
  EXPECT_THROW(Adam<float>(AdamConfig{1.0, 0.999, 1e-8}, 2), std::invalid_argument);
  EXPECT_THROW(Adam<float>(AdamConfig{0.9, 0.999, 0.0}, 2), std::invalid_argument);
  Adam<float> adam(AdamConfig{}, 2);
  Eigen::VectorXf p = Eigen::VectorXf::Zero(2);
  EXPECT_THROW(adam.Step(0.1, Eigen::VectorXf::Zero(3), p), std::invalid_argument);
  EXPECT_THROW(adam.Step(-0.1, Eigen::VectorXf::Zero(2), p), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::math
