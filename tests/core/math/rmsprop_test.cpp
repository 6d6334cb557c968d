#include "core/math/rmsprop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm::core::math {
namespace {

TEST(RmsProp, StepsMatchFormulaForBothInitialisations) {
  for (double s0 : {0.0, 1.0}) {
    const RmsPropConfig c{0.9, 1e-8, s0};
    RmsProp<double> opt(c, 1);
    Eigen::VectorXd p = Eigen::VectorXd::Zero(1);
    double s = s0;
    double expected = 0.0;
    for (double g : {0.5, -2.0, 1.5}) {
      opt.Step(0.1, Eigen::VectorXd::Constant(1, g), p);
      s = 0.9 * s + 0.1 * g * g;
      expected -= 0.1 * g / (std::sqrt(s) + 1e-8);
      EXPECT_NEAR(p(0), expected, 1e-12);
    }
  }
}

// The DESIGN.md §6 hazard in numbers: from s = 0 the first step is ~lr/sqrt(1 - decay) whatever
// the gradient's size; from s = 1 (TF 1) a small gradient gives a small step.
TEST(RmsProp, FirstStepSizeDependsOnInitialMeanSquare) {
  const Eigen::VectorXd g = Eigen::VectorXd::Constant(1, 0.01);
  RmsProp<double> zero_init(RmsPropConfig{0.9, 1e-8, 0.0}, 1);
  RmsProp<double> one_init(RmsPropConfig{0.9, 1e-8, 1.0}, 1);
  Eigen::VectorXd p0 = Eigen::VectorXd::Zero(1);
  Eigen::VectorXd p1 = Eigen::VectorXd::Zero(1);
  zero_init.Step(0.1, g, p0);
  one_init.Step(0.1, g, p1);
  EXPECT_NEAR(p0(0), -0.1 / std::sqrt(0.1), 1e-6);
  EXPECT_NEAR(p1(0), -0.1 * 0.01 / (std::sqrt(0.9 + 0.1 * 1e-4) + 1e-8), 1e-15);
}

TEST(RmsProp, MinimisesQuadraticAndResets) {
  RmsProp<float> opt(RmsPropConfig{}, 2);
  Eigen::VectorXf p = (Eigen::VectorXf(2) << 5.0f, -3.0f).finished();
  const Eigen::VectorXf target = (Eigen::VectorXf(2) << 1.0f, 2.0f).finished();
  for (int t = 0; t < 3000; ++t) {
    const Eigen::VectorXf grad = 2.0f * (p - target);
    opt.Step(t < 2000 ? 0.01 : 0.001, grad, p);
  }
  EXPECT_LT((p - target).norm(), 1e-2f);
  opt.Reset();
  EXPECT_EQ(opt.StepCount(), 0);
}

TEST(RmsProp, RejectsBadInput) {
  EXPECT_THROW(RmsProp<float>(RmsPropConfig{1.0, 1e-8, 0.0}, 2), std::invalid_argument);
  EXPECT_THROW(RmsProp<float>(RmsPropConfig{0.9, -1.0, 0.0}, 2), std::invalid_argument);
  EXPECT_THROW(RmsProp<float>(RmsPropConfig{0.9, 1e-8, -1.0}, 2), std::invalid_argument);
  RmsProp<float> opt(RmsPropConfig{}, 2);
  Eigen::VectorXf p = Eigen::VectorXf::Zero(2);
  EXPECT_THROW(opt.Step(0.1, Eigen::VectorXf::Zero(1), p), std::invalid_argument);
  EXPECT_THROW(opt.Step(std::nan(""), Eigen::VectorXf::Zero(2), p), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::math
