#include "core/math/grad_clip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarm::core::math {
namespace {

TEST(ClipByGlobalNorm, ScalesDownToMaxNormKeepingDirection) {
  Eigen::VectorXf g = (Eigen::VectorXf(3) << 3.0f, 4.0f, 12.0f).finished();  // norm 13
  const Eigen::VectorXf before = g;
  EXPECT_NEAR(ClipByGlobalNorm<float>(g, 6.5), 13.0, 1e-5);
  EXPECT_NEAR(g.norm(), 6.5f, 1e-5f);
  EXPECT_TRUE(g.isApprox(0.5f * before, 1e-6f));
}

TEST(ClipByGlobalNorm, LeavesSmallGradientsAlone) {
  Eigen::VectorXd g = (Eigen::VectorXd(2) << 0.3, -0.4).finished();
  const Eigen::VectorXd before = g;
  EXPECT_NEAR(ClipByGlobalNorm<double>(g, 1.0), 0.5, 1e-15);
  EXPECT_TRUE((g.array() == before.array()).all());
}

TEST(ClipByGlobalNorm, BoundsNormOfLargeRandomGradients) {
  Eigen::VectorXf g(10000);
  for (int i = 0; i < g.size(); ++i) g(i) = std::sin(0.37f * i) * 100.0f;
  ClipByGlobalNorm<float>(g, 1.0);
  EXPECT_LE(g.cast<double>().norm(), 1.0 + 1e-6);
}

TEST(ClipByGlobalNorm, NonFiniteGradientIsReportedNotTouched) {
  Eigen::VectorXd g =
      (Eigen::VectorXd(2) << std::numeric_limits<double>::infinity(), 1.0).finished();
  EXPECT_FALSE(std::isfinite(ClipByGlobalNorm<double>(g, 1.0)));
  EXPECT_EQ(g(1), 1.0);
  EXPECT_THROW(ClipByGlobalNorm<double>(g, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::math
