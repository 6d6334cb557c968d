#include "core/control/unicycle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/math/rng.hpp"

namespace swarm::core::control {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(UnicycleTest, LimitsHoldForArbitraryCommands) {
  const UnicycleLimits limits{0.5, 0.2 * kPi};
  math::Rng rng = math::MakeRng(3, {1});
  std::uniform_real_distribution<double> big(-10.0, 10.0);
  UnicycleState s;
  for (int k = 0; k < 2000; ++k) {
    const UnicycleCommand u{big(rng), big(rng)};
    const UnicycleState before = s;
    const UnicycleCommand c = Clamp(limits, u);
    EXPECT_GE(c.v_mps, 0.0);
    EXPECT_LE(c.v_mps, limits.v_max_mps);
    EXPECT_LE(std::abs(c.dpsi_rad), limits.max_turn_rad);
    StepUnicycle(limits, u, 0.2, &s);
    EXPECT_LE((s.p_m - before.p_m).norm(), 0.2 * limits.v_max_mps + 1e-12);
    EXPECT_LE(std::abs(WrapAngle(s.psi_rad - before.psi_rad)), limits.max_turn_rad + 1e-12);
    EXPECT_GT(s.psi_rad, -kPi);
    EXPECT_LE(s.psi_rad, kPi);
  }
  const UnicycleCommand nan = Clamp(limits, {std::nan(""), std::nan("")});
  EXPECT_EQ(nan.v_mps, 0.0);
  EXPECT_EQ(nan.dpsi_rad, 0.0);
}

TEST(UnicycleTest, StepTurnsFirstThenDrivesEq15) {
  UnicycleState s{{1.0, 2.0}, 0.0};
  StepUnicycle({1.0, kPi}, {0.5, kPi / 2.0}, 0.2, &s);
  EXPECT_NEAR(s.psi_rad, kPi / 2.0, 1e-15);
  EXPECT_NEAR(s.p_m.x(), 1.0, 1e-15);
  EXPECT_NEAR(s.p_m.y(), 2.0 + 0.2 * 0.5, 1e-15);
}

TEST(UnicycleTest, CartesianToUnicycleTurnsTowardsTheVelocity) {
  const UnicycleLimits limits{0.5, 0.2 * kPi};
  // Aligned: no turn, full projection.
  UnicycleCommand u = CartesianToUnicycle(limits, 0.0, {0.3, 0.0});
  EXPECT_NEAR(u.v_mps, 0.3, 1e-15);
  EXPECT_NEAR(u.dpsi_rad, 0.0, 1e-15);
  // 90 degrees left: turn by the limit, drive cos(90 - 36 degrees) of the speed.
  u = CartesianToUnicycle(limits, 0.0, {0.0, 0.4});
  EXPECT_NEAR(u.dpsi_rad, 0.2 * kPi, 1e-15);
  EXPECT_NEAR(u.v_mps, 0.4 * std::cos(0.5 * kPi - 0.2 * kPi), 1e-15);
  // Behind: turn, but do not drive away from the target direction.
  u = CartesianToUnicycle(limits, 0.0, {-1.0, -1e-9});
  EXPECT_NEAR(std::abs(u.dpsi_rad), 0.2 * kPi, 1e-15);
  EXPECT_EQ(u.v_mps, 0.0);
  // Small heading error within the limit: turn exactly onto it and cap the speed.
  u = CartesianToUnicycle(limits, 0.1, {2.0 * std::cos(0.3), 2.0 * std::sin(0.3)});
  EXPECT_NEAR(u.dpsi_rad, 0.2, 1e-12);
  EXPECT_NEAR(u.v_mps, 0.5, 1e-15);
  u = CartesianToUnicycle(limits, 1.0, Eigen::Vector2d::Zero());
  EXPECT_EQ(u.v_mps, 0.0);
  EXPECT_EQ(u.dpsi_rad, 0.0);
}

TEST(UnicycleTest, CombineAddsTheCorrectionAndClampsEq14) {
  const UnicycleLimits limits{0.5, 0.2 * kPi};
  UnicycleCommand u = CombineCommands(limits, {0.3, 0.1}, {0.1, -0.3});
  EXPECT_NEAR(u.v_mps, 0.4, 1e-15);
  EXPECT_NEAR(u.dpsi_rad, -0.2, 1e-15);
  u = CombineCommands(limits, {0.45, 0.5}, {0.25, 0.5});
  EXPECT_EQ(u.v_mps, 0.5);
  EXPECT_EQ(u.dpsi_rad, 0.2 * kPi);
  u = CombineCommands(limits, {0.1, 0.0}, {-0.25, 0.0});
  EXPECT_EQ(u.v_mps, 0.0);
}

TEST(UnicycleTest, CorrectionForIsTheInverseOfCombineEq14) {
  const UnicycleLimits limits{0.5, 0.2 * kPi};
  const UnicycleCommand consensus{0.3, 0.1};
  const UnicycleCommand wanted{0.125, -0.4};
  const UnicycleCommand a = CorrectionFor(consensus, wanted);
  EXPECT_NEAR(a.v_mps, -0.175, 1e-15);
  EXPECT_NEAR(a.dpsi_rad, -0.5, 1e-15);
  const UnicycleCommand back = CombineCommands(limits, consensus, a);
  EXPECT_NEAR(back.v_mps, wanted.v_mps, 1e-15);
  EXPECT_NEAR(back.dpsi_rad, wanted.dpsi_rad, 1e-15);
}

TEST(UnicycleTest, WrapAngleRange) {
  EXPECT_NEAR(WrapAngle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(2.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.25), -0.25, 1e-15);
}

}  // namespace
}  // namespace swarm::core::control
