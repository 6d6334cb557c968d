#include "core/math/loss.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm::core::math {
namespace {

TEST(Loss, MeanSquaredErrorValueAndGradient) {
  const Eigen::MatrixXd y = (Eigen::MatrixXd(2, 2) << 1.0, 2.0, 3.0, 4.0).finished();
  const Eigen::MatrixXd t = (Eigen::MatrixXd(2, 2) << 0.0, 2.0, 1.0, 1.0).finished();
  Eigen::MatrixXd g;
  // Squared errors 1, 0, 4, 9 over a batch of 2 columns.
  EXPECT_DOUBLE_EQ(MeanSquaredError<double>(y, t, &g), 14.0 / 2.0);
  EXPECT_TRUE(g.isApprox((y - t) * (2.0 / 2.0)));
}

TEST(Loss, MaskedMeanSquaredErrorIgnoresMaskedTargets) {
  const Eigen::MatrixXf y = (Eigen::MatrixXf(2, 3) << 1, 2, 3, 4, 5, 6).finished();
  Eigen::MatrixXf t = (Eigen::MatrixXf(2, 3) << 0, 0, 0, 0, 0, 0).finished();
  const Eigen::MatrixXf m = (Eigen::MatrixXf(2, 3) << 1, 0, 1, 0, 1, 0).finished();
  t(1, 0) = std::nanf("");
  t(0, 1) = std::nanf("");
  Eigen::MatrixXf g;
  // Selected entries y = 1, 3, 5 -> squared errors 1 + 9 + 25 over 3 columns.
  EXPECT_FLOAT_EQ(MaskedMeanSquaredError<float>(y, t, m, &g), 35.0f / 3.0f);
  EXPECT_TRUE(g.allFinite());
  EXPECT_FLOAT_EQ(g(0, 0), 2.0f / 3.0f * 1.0f);
  EXPECT_FLOAT_EQ(g(1, 0), 0.0f);
  EXPECT_FLOAT_EQ(g(1, 1), 2.0f / 3.0f * 5.0f);
}

TEST(Loss, RejectsShapeMismatch) {
  Eigen::MatrixXd g;
  EXPECT_THROW(
      MeanSquaredError<double>(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(3, 2), &g),
      std::invalid_argument);
  EXPECT_THROW(
      MeanSquaredError<double>(Eigen::MatrixXd::Zero(2, 0), Eigen::MatrixXd::Zero(2, 0), &g),
      std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::math
