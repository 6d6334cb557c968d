// Acrobot-v1 against hand-worked steps of Gymnasium's formulas (../shared/specs/envs.md). The
// full-step numbers were computed from the spec's equations with Python floats (glibc sin/cos),
// independently of the C++ code; the port must match them bit for bit.
#include "core/envs/acrobot.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

namespace swarm::core::envs {
namespace {

constexpr double kPi = std::numbers::pi;

void ExpectState(const AcrobotState& s, double t1, double t2, double d1, double d2) {
  EXPECT_EQ(s.theta1, t1);
  EXPECT_EQ(s.theta2, t2);
  EXPECT_EQ(s.dtheta1, d1);
  EXPECT_EQ(s.dtheta2, d2);
}

TEST(AcrobotTest, FirstRungeKuttaStageFromRestMatchesTheEquations) {
  // Hanging straight down at rest, torque +1: cos(theta2) = 1, so d1 = 0.25 + (1 + 0.25 + 1) +
  // 1 + 1 = 4.5 and d2 = (0.25 + 0.5) + 1 = 1.75; phi1 = phi2 = 0 up to cos(-pi/2) ~ 6e-17, so
  // ddtheta2 = 1 / (1.25 - 1.75^2 / 4.5) = 4.5 / 2.5625 and ddtheta1 = -1.75 ddtheta2 / 4.5.
  // Over dt = 0.2 s the angles move by about ddtheta dt^2 / 2 and the speeds by ddtheta dt.
  const double ddtheta2 = 4.5 / 2.5625;
  const double ddtheta1 = -1.75 * ddtheta2 / 4.5;
  Acrobot env;
  env.SetState({0.0, 0.0, 0.0, 0.0});
  const EnvStep s = env.Step(2);
  const AcrobotState st = env.State();
  EXPECT_NEAR(st.theta1, 0.5 * ddtheta1 * 0.04, 2e-3);
  EXPECT_NEAR(st.theta2, 0.5 * ddtheta2 * 0.04, 2e-3);
  EXPECT_NEAR(st.dtheta1, ddtheta1 * 0.2, 2e-2);
  EXPECT_NEAR(st.dtheta2, ddtheta2 * 0.2, 2e-2);
  // The whole RK4 step, bit for bit.
  ExpectState(st, -0.013262967177227795, 0.034287229347385442, -0.12866185280996106,
              0.33450108998660194);
  EXPECT_EQ(s.reward, -1.0);
  EXPECT_FALSE(s.terminated);
  EXPECT_FALSE(s.truncated);
}

TEST(AcrobotTest, GeneralStateStepsBitForBit) {
  Acrobot env;
  env.SetState({0.3, -0.7, 1.2, -2.1});
  const EnvStep s = env.Step(0);  // torque -1
  ExpectState(env.State(), 0.49377863211224909, -1.0366626380541915, 0.70401549219602433,
              -1.2224855046599377);
  const AcrobotState st = env.State();
  ASSERT_EQ(s.observation.size(), Acrobot::kObsDim);
  EXPECT_EQ(s.observation[0], static_cast<float>(std::cos(st.theta1)));
  EXPECT_EQ(s.observation[1], static_cast<float>(std::sin(st.theta1)));
  EXPECT_EQ(s.observation[2], static_cast<float>(std::cos(st.theta2)));
  EXPECT_EQ(s.observation[3], static_cast<float>(std::sin(st.theta2)));
  EXPECT_EQ(s.observation[4], static_cast<float>(st.dtheta1));
  EXPECT_EQ(s.observation[5], static_cast<float>(st.dtheta2));
}

TEST(AcrobotTest, AnglesWrapIntoMinusPiToPi) {
  // Both links cross +-pi during the step and come back in by one whole turn.
  Acrobot env;
  env.SetState({kPi - 0.01, -kPi + 0.01, 3.0, -3.0});
  env.Step(1);
  ExpectState(env.State(), -2.5282851434276994, 2.5229255381447238, 3.3539422132075347,
              -3.4573159876965907);
  // Exactly pi is inside [-pi, pi] and stays (no torque, no speed: it barely moves).
  env.SetState({kPi, 0.0, 0.0, 0.0});
  env.Step(1);
  EXPECT_EQ(env.State().theta1, kPi);
}

TEST(AcrobotTest, SpeedsAreClampedToFourAndNinePi) {
  Acrobot env;
  env.SetState({0.0, 0.0, 4 * kPi + 1.0, -9 * kPi - 1.0});
  env.Step(1);
  EXPECT_EQ(env.State().dtheta1, 4 * kPi);
  EXPECT_EQ(env.State().dtheta2, -9 * kPi);
  EXPECT_EQ(env.State().theta1, 2.5213235564585741);
  EXPECT_EQ(env.State().theta2, 0.78423845999468522);
}

TEST(AcrobotTest, TerminatesWhenTheTipIsAboveOneLinkAndRewardsZeroThen) {
  Acrobot env;
  // Upright (theta1 = pi, theta2 = 0): tip height -cos(pi) - cos(pi) = 2 > 1.
  env.SetState({kPi, 0.0, 0.0, 0.0});
  const EnvStep up = env.Step(1);
  EXPECT_TRUE(up.terminated);
  EXPECT_EQ(up.reward, 0.0);
  // First link horizontal, second folded straight up: tip height -cos(pi/2) - cos(pi) = 1,
  // not > 1 (the speeds are 0 and the motion in 0.2 s lowers it).
  env.SetState({kPi / 2, kPi / 2, 0.0, 0.0});
  const EnvStep level = env.Step(1);
  EXPECT_FALSE(level.terminated);
  EXPECT_EQ(level.reward, -1.0);
}

TEST(AcrobotTest, TruncatesAt500Steps) {
  Acrobot env;
  env.SetState({0.0, 0.0, 0.0, 0.0}, 498);
  EXPECT_FALSE(env.Step(1).truncated);
  const EnvStep last = env.Step(1);
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
  EXPECT_EQ(env.Steps(), 500);
}

TEST(AcrobotTest, RejectsActionsOutsideZeroToTwo) {
  Acrobot env;
  EXPECT_THROW(env.Step(-1), std::invalid_argument);
  EXPECT_THROW(env.Step(3), std::invalid_argument);
  EXPECT_THROW(env.SetState({}, -1), std::invalid_argument);
}

TEST(AcrobotTest, StateVectorRoundTripsAndReplays) {
  Acrobot a;
  a.SetState({0.3, -0.7, 1.2, -2.1});
  a.Step(2);
  const Eigen::VectorXd v = a.StateVector();
  ASSERT_EQ(v.size(), Acrobot::kStateDim);
  EXPECT_EQ(v(0), a.State().theta1);
  EXPECT_EQ(v(3), a.State().dtheta2);
  Acrobot b;
  b.SetStateVector(v);
  EXPECT_EQ(b.StateVector(), v);
  EXPECT_EQ(a.Step(0).observation, b.Step(0).observation);
  EXPECT_EQ(a.StateVector(), b.StateVector());
  EXPECT_THROW(b.SetStateVector(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(AcrobotTest, ResetDrawsSmallFloat32States) {
  Acrobot a;
  Acrobot b;
  math::Rng r1(11);
  math::Rng r2(11);
  EXPECT_EQ(a.Reset(r1), b.Reset(r2));
  for (int k = 0; k < 100; ++k) {
    a.Reset(r1);
    EXPECT_EQ(a.Steps(), 0);
    for (int i = 0; i < Acrobot::kStateDim; ++i) {
      const double x = a.StateVector()(i);
      EXPECT_GE(x, -0.1);
      EXPECT_LT(x, 0.1);
      // A float32 value: the low 29 of the 52 mantissa bits are zero (|x| is a normal float).
      EXPECT_EQ(std::bit_cast<std::uint64_t>(x) & ((std::uint64_t{1} << 29) - 1), 0u) << x;
    }
  }
}

}  // namespace
}  // namespace swarm::core::envs
