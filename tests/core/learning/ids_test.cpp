#include "core/learning/ids.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/math/bayes_linreg.hpp"

namespace swarm::core::learning {
namespace {

Eigen::VectorXd V(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

TEST(Ids, ZeroUncertaintyPlaysTheBestMean) {
  // Delta = {1, 0}; both I = 1e-5: ratios 1e5 and 0.
  const InformationDirected ids{0.1, 2.0, 1e-5, 1e-8};
  EXPECT_EQ(IdsDecide(ids, V({0.0, 1.0}), V({0.0, 0.0}), V({1.0, 1.0})), 1);
  EXPECT_EQ(IdsDecide(ids, V({2.0, 1.0, -1.0}), V({0.0, 0.0, 0.0}), V({1.0, 1.0, 1.0})), 0);
}

TEST(Ids, HandComputedTradeOffAndExponent) {
  // lambda = 1. Arm 0: mean 1, zeta 0.5 -> [0.5, 1.5]. Arm 1: mean 0.5, zeta 1 -> [-0.5, 1.5].
  // Delta = {1.5 - 0.5, 1.5 + 0.5} = {1, 2}; I = {log 1.25, log 2} + 1e-5 = {0.22315, 0.69315}.
  // p = 2: 1/0.22315 = 4.481 < 4/0.69315 = 5.771 -> arm 0.
  // p = 1: 4.481 > 2/0.69315 = 2.885 -> arm 1 (the text's Delta/I would explore).
  const Eigen::VectorXd mean = V({1.0, 0.5});
  const Eigen::VectorXd zeta2 = V({0.25, 1.0});
  const Eigen::VectorXd sigma2 = V({1.0, 1.0});
  InformationDirected ids{1.0, 2.0, 1e-5, 1e-8};
  EXPECT_EQ(IdsDecide(ids, mean, zeta2, sigma2), 0);
  ids.regret_exponent = 1.0;
  EXPECT_EQ(IdsDecide(ids, mean, zeta2, sigma2), 1);
}

TEST(Ids, PrefersInformativeArmWhenRegretsAreClose) {
  // lambda = 1. Arm 0: mean 1.0, zeta 0.1 -> [0.9, 1.1]; arm 1: mean 0.9, zeta 1 -> [-0.1, 1.9].
  // Delta = {1.0, 2.0}; I = {log 1.01, log 2} + 1e-5 = {0.009960, 0.693157};
  // ratios {100.4, 5.771}: IDS plays the lower-mean but informative arm 1.
  const InformationDirected ids{1.0, 2.0, 1e-5, 1e-8};
  EXPECT_EQ(IdsDecide(ids, V({1.0, 0.9}), V({0.01, 1.0}), V({1.0, 1.0})), 1);
  // Large noise on arm 1 makes its observation uninformative: sigma2 = 1000 gives
  // I = log(1.001) = 0.0009995, ratio 4001 > 100.4 -> arm 0.
  EXPECT_EQ(IdsDecide(ids, V({1.0, 0.9}), V({0.01, 1.0}), V({1.0, 1000.0})), 0);
}

TEST(Ids, FloorKeepsZeroNoiseFinite) {
  // sigma2 = 0 is floored; with zeta2 = 0 as well, I = offset, and the ratio stays finite.
  const InformationDirected ids{0.1, 2.0, 1e-5, 1e-8};
  EXPECT_EQ(IdsDecide(ids, V({0.0, 1.0}), V({0.0, 0.0}), V({0.0, 0.0})), 1);
}

TEST(Ids, RejectsBadInput) {
  const InformationDirected ids;
  EXPECT_THROW(IdsDecide(ids, V({0.0, 1.0}), V({0.0}), V({1.0, 1.0})), std::invalid_argument);
  EXPECT_THROW(Validate(InformationDirected{-0.1, 2.0, 1e-5, 1e-8}), std::invalid_argument);
  EXPECT_THROW(Validate(InformationDirected{NAN, 2.0, 1e-5, 1e-8}), std::invalid_argument);
  EXPECT_THROW(Validate(InformationDirected{0.1, 0.0, 1e-5, 1e-8}), std::invalid_argument);
  EXPECT_NO_THROW(Validate(InformationDirected{}));
}

TEST(Ids, ScaledVarianceKeepsPlayingTheRewardingArm) {
  // DESIGN.md §6: arm 0 always returns exactly 0 ("don't eat"), arm 1 returns ~1 ("eat a safe
  // mushroom"). With the scaled zeta^2 = (b/(a-1)) phi' Lambda^-1 phi and sigma^2 = b/(a-1), the
  // constant arm's information gain stays finite and IDS keeps playing arm 1.
  const math::BayesLinRegConfig prior{2, 0.25, 6.0, 6.0};
  std::vector<math::BayesLinReg> arms(2, math::BayesLinReg(prior));
  const Eigen::VectorXd phi = V({1.0, 0.5});
  for (int k = 0; k < 500; ++k) {
    arms[0].Update(phi, 0.0);
    arms[1].Update(phi, 1.0 + (k % 2 == 0 ? 0.5 : -0.5));
  }
  DecisionWorkspace ws;
  const InformationDirected ids;
  EXPECT_EQ(SelectIds(ids, arms, phi, &ws), 1);
  // The statistics SelectIds used: finite information for the constant arm.
  const double info0 = std::log1p(ws.zeta2[0] / ws.sigma2[0]);
  EXPECT_TRUE(std::isfinite(info0));
  EXPECT_GT(ws.sigma2[0], 0.0);
  EXPECT_NEAR(ws.mean[1], 1.0, 0.01);
}

}  // namespace
}  // namespace swarm::core::learning
