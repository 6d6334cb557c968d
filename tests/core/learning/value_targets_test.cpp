// The value kernel on hand-worked cases: the bootstrap discount, ties of the greedy index, the
// mean Bellman target, the C51 projection (Eq. 5) and the cross-entropy gradient (Eq. 6) against
// finite differences.
#include "core/learning/value_targets.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarm::core::learning {
namespace {

TEST(ValueTargetsTest, BootstrapDiscountIsGammaToTheStepsAndZeroAtATerminal) {
  EXPECT_DOUBLE_EQ(BootstrapDiscount(0.9, 1, false), 0.9);
  EXPECT_DOUBLE_EQ(BootstrapDiscount(0.9, 3, false), 0.729);
  EXPECT_DOUBLE_EQ(BootstrapDiscount(1.0, 5, false), 1.0);
  EXPECT_EQ(BootstrapDiscount(0.9, 3, true), 0.0);
  EXPECT_EQ(BootstrapDiscount(0.0, 1, false), 0.0);
}

TEST(ValueTargetsTest, GreedyIndexTakesTheLowestIndexOnTies) {
  EXPECT_EQ(GreedyIndex(Eigen::Vector3d(1.0, 3.0, 3.0)), 1);
  EXPECT_EQ(GreedyIndex(Eigen::Vector3d(2.0, 2.0, 2.0)), 0);
  EXPECT_EQ(GreedyIndex(Eigen::Vector3d(-1.0, -3.0, -0.5)), 2);
  EXPECT_EQ(GreedyIndex(Eigen::VectorXd::Constant(1, 7.0)), 0);
}

TEST(ValueTargetsTest, MeanBellmanTargetBootstrapsFromTheBestNextValue) {
  const Eigen::Vector3d next(0.5, 2.0, -1.0);
  EXPECT_DOUBLE_EQ(MeanBellmanTarget(1.0, 0.5, next), 2.0);  // 1 + 0.5 * 2
  EXPECT_EQ(MeanBellmanTarget(0.25, BootstrapDiscount(0.9, 2, true), next), 0.25);
  // An n-step transition: r already sums its rewards, the value of x' counts with gamma^n.
  EXPECT_DOUBLE_EQ(MeanBellmanTarget(1.5, BootstrapDiscount(0.5, 3, false), next), 1.75);
}

// Support z = {-2, -1, 0, 1, 2} (dz = 1).
const math::CategoricalSupport kSupport{5, -2.0, 2.0};

TEST(ValueTargetsTest, C51TargetIsTheHandWorkedProjection) {
  const Eigen::VectorXf p_next{{0.1f, 0.2f, 0.3f, 0.4f, 0.0f}};
  const Eigen::VectorXf logits = Eigen::VectorXf::Zero(5);
  Eigen::VectorXf m;
  Eigen::VectorXf grad;
  // r = 0.5, discount 0.5: Tz = {-0.5, 0, 0.5, 1, 1.5}. The mass at -0.5 and 0.5 splits evenly
  // between its two neighbours; 0 and 1 land on atoms.
  C51Loss(kSupport, 0.5, 0.5, p_next, logits, &m, &grad);
  const Eigen::VectorXf expected{{0.0f, 0.05f, 0.4f, 0.55f, 0.0f}};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(m[i], expected[i], 1e-7) << "atom " << i;
  // r = 1.5, discount 1: Tz = {-0.5, 0.5, 1.5, 2.5, 3.5}, the last two clipped to v_max = 2.
  C51Loss(kSupport, 1.5, 1.0, p_next, logits, &m, &grad);
  const Eigen::VectorXf clipped{{0.0f, 0.05f, 0.15f, 0.25f, 0.55f}};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(m[i], clipped[i], 1e-7) << "atom " << i;
  // A terminal transition: all mass around r = 0.25, whatever p_next says.
  C51Loss(kSupport, 0.25, BootstrapDiscount(0.9, 1, true), p_next, logits, &m, &grad);
  const Eigen::VectorXf terminal{{0.0f, 0.0f, 0.75f, 0.25f, 0.0f}};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(m[i], terminal[i], 1e-7) << "atom " << i;
}

TEST(ValueTargetsTest, C51LossIsTheCrossEntropyAndItsGradientMatchesFiniteDifferences) {
  const Eigen::VectorXf p_next{{0.1f, 0.2f, 0.3f, 0.4f, 0.0f}};
  const Eigen::VectorXf logits{{0.3f, -0.2f, 1.1f, 0.4f, -0.7f}};
  Eigen::VectorXf m;
  Eigen::VectorXf grad;
  const float loss = C51Loss(kSupport, 0.5, 0.5, p_next, logits, &m, &grad);
  // -sum_i m_i log softmax(logits)_i, with m the projection above.
  const Eigen::ArrayXd l = logits.cast<double>().array();
  const Eigen::ArrayXd log_p = l - std::log(l.exp().sum());
  EXPECT_NEAR(loss, -(m.cast<double>().array() * log_p).sum(), 1e-6);
  const double h = 1e-2;
  for (int i = 0; i < 5; ++i) {
    Eigen::VectorXf up = logits;
    Eigen::VectorXf down = logits;
    up[i] += static_cast<float>(h);
    down[i] -= static_cast<float>(h);
    Eigen::VectorXf unused_m;
    Eigen::VectorXf unused_grad;
    const double fd = (C51Loss(kSupport, 0.5, 0.5, p_next, up, &unused_m, &unused_grad) -
                       C51Loss(kSupport, 0.5, 0.5, p_next, down, &unused_m, &unused_grad)) /
                      (2.0 * h);
    EXPECT_NEAR(grad[i], fd, 1e-3) << "logit " << i;
  }
}

TEST(ValueTargetsTest, C51LossChecksSizes) {
  Eigen::VectorXf m;
  Eigen::VectorXf grad;
  const Eigen::VectorXf p = Eigen::VectorXf::Constant(5, 0.2f);
  EXPECT_THROW(C51Loss(kSupport, 0.0, 0.9, Eigen::VectorXf::Constant(4, 0.25f),
                       Eigen::VectorXf::Zero(5), &m, &grad),
               std::invalid_argument);
  EXPECT_THROW(C51Loss(kSupport, 0.0, 0.9, p, Eigen::VectorXf::Zero(4), &m, &grad),
               std::invalid_argument);
  EXPECT_THROW(C51Loss(kSupport, std::numeric_limits<double>::quiet_NaN(), 0.9, p,
                       Eigen::VectorXf::Zero(5), &m, &grad),
               std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::learning
