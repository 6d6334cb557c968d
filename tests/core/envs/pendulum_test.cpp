// Pendulum-v1 and its sparse variants against hand-worked steps of Gymnasium's formulas
// (../shared/specs/envs.md; paper §VII-C for the sparse rewards).
#include "core/envs/pendulum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace swarm::core::envs {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::VectorXd Torque(double u) { return Eigen::VectorXd::Constant(1, u); }

TEST(PendulumTest, OneStepMatchesTheFormulas) {
  Pendulum env;
  env.SetState({1.0, 0.5});
  const EnvStep s = env.Step(Torque(1.5));
  // Reward from the old state: -(1^2 + 0.1 * 0.5^2 + 0.001 * 1.5^2) = -1.02725.
  EXPECT_DOUBLE_EQ(s.reward, -1.02725);
  // theta_dot' = 0.5 + (15 sin(1) + 3 * 1.5) 0.05, sin(1) = 0.8414709848078965;
  // theta' = 1 + 0.05 theta_dot' (semi-implicit: the new speed).
  const double theta_dot = 0.5 + (15 * 0.8414709848078965 + 4.5) * 0.05;
  EXPECT_DOUBLE_EQ(env.State().theta_dot, theta_dot);
  EXPECT_DOUBLE_EQ(env.State().theta, 1.0 + 0.05 * theta_dot);
  EXPECT_EQ(env.State().theta_dot, 1.3561032386059226);  // bit for bit (Python floats)
  EXPECT_EQ(env.State().theta, 1.0678051619302962);
  EXPECT_FALSE(s.terminated);
  EXPECT_FALSE(s.truncated);
  ASSERT_EQ(s.observation.size(), Pendulum::kObsDim);
  EXPECT_EQ(s.observation[0], static_cast<float>(std::cos(env.State().theta)));
  EXPECT_EQ(s.observation[1], static_cast<float>(std::sin(env.State().theta)));
  EXPECT_EQ(s.observation[2], static_cast<float>(env.State().theta_dot));
}

TEST(PendulumTest, TorqueIsClippedToTwoInTheDynamicsAndTheCost) {
  Pendulum a;
  Pendulum b;
  a.SetState({0.0, 0.0});
  b.SetState({0.0, 0.0});
  const EnvStep sa = a.Step(Torque(5.0));
  const EnvStep sb = b.Step(Torque(2.0));
  EXPECT_EQ(a.StateVector(), b.StateVector());
  EXPECT_EQ(a.State().theta_dot, 3.0 * 2.0 * 0.05);
  EXPECT_DOUBLE_EQ(sa.reward, -0.001 * 4.0);
  EXPECT_EQ(sa.reward, sb.reward);
  a.SetState({0.0, 0.0});
  EXPECT_EQ(a.Step(Torque(-7.0)).reward, sb.reward);
  EXPECT_EQ(a.State().theta_dot, -(3.0 * 2.0 * 0.05));
}

TEST(PendulumTest, SpeedIsClampedToEightAndThetaIsNotWrapped) {
  Pendulum env;
  env.SetState({kPi / 2, 7.9});
  env.Step(Torque(2.0));  // 7.9 + (15 + 6) 0.05 > 8
  EXPECT_EQ(env.State().theta_dot, 8.0);
  EXPECT_EQ(env.State().theta, kPi / 2 + 8.0 * 0.05);
  env.SetState({3.1, 8.0});
  env.Step(Torque(0.0));
  EXPECT_GT(env.State().theta, kPi);  // the state keeps growing past pi
  env.SetState({-kPi / 2, -7.9});
  env.Step(Torque(-2.0));
  EXPECT_EQ(env.State().theta_dot, -8.0);
}

TEST(PendulumTest, TheCostWrapsTheAngle) {
  EXPECT_EQ(WrapPendulumAngle(0.0), 0.0);
  EXPECT_EQ(WrapPendulumAngle(kPi), -kPi);  // [-pi, pi): pi maps to -pi
  EXPECT_EQ(WrapPendulumAngle(-kPi), -kPi);
  EXPECT_EQ(WrapPendulumAngle(3 * kPi), -kPi);
  EXPECT_EQ(WrapPendulumAngle(-kPi - 0.2), 2.9415926535897929);  // floor modulo
  EXPECT_NEAR(WrapPendulumAngle(2 * kPi + 0.3), 0.3, 1e-15);
  EXPECT_NEAR(WrapPendulumAngle(-0.3 - 4 * kPi), -0.3, 1e-14);
  // In the reward: 2 pi + 0.3 costs like 0.3 (to rounding); the Python-float reference values.
  Pendulum env;
  env.SetState({2 * kPi + 0.3, 0.0});
  EXPECT_EQ(env.Step(Torque(0.0)).reward, -0.090000000000000427);
  env.SetState({0.3, 0.0});
  EXPECT_EQ(env.Step(Torque(0.0)).reward, -0.0899999999999999);
  // Hanging straight down (wrap(pi) = -pi) is the worst angle: -(pi^2).
  env.SetState({kPi, 0.0});
  EXPECT_EQ(env.Step(Torque(0.0)).reward, -(kPi * kPi));
}

TEST(PendulumTest, NeverTerminatesAndTruncatesAt200) {
  Pendulum env;
  env.SetState({0.0, 0.0}, 198);
  const EnvStep before = env.Step(Torque(0.0));
  EXPECT_FALSE(before.truncated);
  EXPECT_FALSE(before.terminated);
  const EnvStep last = env.Step(Torque(0.0));
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
}

TEST(PendulumTest, RejectsNonFiniteOrWronglySizedActions) {
  Pendulum env;
  EXPECT_THROW(env.Step(Torque(std::numeric_limits<double>::quiet_NaN())), std::invalid_argument);
  EXPECT_THROW(env.Step(Torque(-std::numeric_limits<double>::infinity())), std::invalid_argument);
  EXPECT_THROW(env.Step(Eigen::VectorXd::Zero(0)), std::invalid_argument);
  EXPECT_THROW(Pendulum(PendulumConfig{0.0}), std::invalid_argument);
  EXPECT_THROW(Pendulum(PendulumConfig{-0.01}), std::invalid_argument);
}

double SparseReward(double radius, double theta) {
  Pendulum env(PendulumConfig{radius});
  env.SetState({theta, 0.0});
  return env.Step(Torque(0.0)).reward;
}

TEST(PendulumTest, SparseRewardIsOneWithinTheRadiusOfUpright) {
  EXPECT_EQ(SparseReward(kSparsePendulumRadius, 0.0), 1.0);
  EXPECT_EQ(SparseReward(kSparsePendulumRadius, 0.0099), 1.0);
  EXPECT_EQ(SparseReward(kSparsePendulumRadius, -0.0099), 1.0);
  EXPECT_EQ(SparseReward(kSparsePendulumRadius, 0.0101), 0.0);
  EXPECT_EQ(SparseReward(kSparsePendulumRadius, -0.0101), 0.0);
  EXPECT_EQ(SparseReward(kSparsePendulumRadius, kPi), 0.0);
  EXPECT_EQ(SparseReward(kSparsePendulumRadius, 2 * kPi + 0.005), 1.0);  // wrapped
  EXPECT_EQ(SparseReward(kSparsePendulumRadius, -2 * kPi + 0.02), 0.0);
  EXPECT_EQ(SparseReward(kMoreSparsePendulumRadius, 0.00099), 1.0);
  EXPECT_EQ(SparseReward(kMoreSparsePendulumRadius, -0.00099), 1.0);
  EXPECT_EQ(SparseReward(kMoreSparsePendulumRadius, 0.00101), 0.0);
  EXPECT_EQ(SparseReward(kMoreSparsePendulumRadius, 0.0099), 0.0);
  // "Within" includes the boundary: 2^-7 wraps exactly onto itself.
  EXPECT_EQ(WrapPendulumAngle(0x1p-7), 0x1p-7);
  EXPECT_EQ(SparseReward(0x1p-7, 0x1p-7), 1.0);
  EXPECT_EQ(SparseReward(0x1p-7, -0x1p-7), 1.0);
  EXPECT_EQ(SparseReward(0x1p-7, 0x1p-7 + 1e-12), 0.0);
}

TEST(PendulumTest, SparseVariantsHaveTheSameDynamics) {
  Pendulum dense;
  Pendulum sparse(PendulumConfig{kSparsePendulumRadius});
  dense.SetState({0.7, -1.3});
  sparse.SetState({0.7, -1.3});
  for (int k = 0; k < 20; ++k) {
    const EnvStep a = dense.Step(Torque(0.1 * k - 1.0));
    const EnvStep b = sparse.Step(Torque(0.1 * k - 1.0));
    EXPECT_EQ(a.observation, b.observation);
  }
  EXPECT_EQ(dense.StateVector(), sparse.StateVector());
}

TEST(PendulumTest, StateVectorRoundTripsAndResetDrawsTheSpecRanges) {
  Pendulum a;
  a.SetStateVector(Eigen::Vector2d(12.5, -3.0));
  EXPECT_EQ(a.State().theta, 12.5);
  EXPECT_EQ(a.StateVector(), Eigen::Vector2d(12.5, -3.0));
  EXPECT_THROW(a.SetStateVector(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  math::Rng rng(9);
  for (int k = 0; k < 200; ++k) {
    a.Reset(rng);
    EXPECT_GE(a.State().theta, -kPi);
    EXPECT_LT(a.State().theta, kPi);
    EXPECT_GE(a.State().theta_dot, -1.0);
    EXPECT_LT(a.State().theta_dot, 1.0);
  }
}

}  // namespace
}  // namespace swarm::core::envs
