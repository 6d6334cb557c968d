// MountainCarContinuous-v0 against hand-worked steps of Gymnasium's formulas
// (../shared/specs/envs.md): float64 arithmetic, float32 storage, unclipped-action reward.
#include "core/envs/mountain_car_continuous.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarm::core::envs {
namespace {

Eigen::VectorXd Force(double a) { return Eigen::VectorXd::Constant(1, a); }
double Float32(double x) { return static_cast<double>(static_cast<float>(x)); }

TEST(MountainCarContinuousTest, OneStepMatchesTheFormulasAndIsStoredAsFloat32) {
  MountainCarContinuous env;
  env.SetState({-0.5, 0.0});
  const EnvStep s = env.Step(Force(0.5));
  // v = 0.5 * 0.0015 - 0.0025 cos(-1.5) with cos(1.5) = 0.0707372016677029...; p = -0.5 + v;
  // both rounded to float32.
  const double v = 0.5 * 0.0015 - 0.0025 * 0.070737201667702906;
  EXPECT_EQ(env.State().velocity, Float32(v));
  EXPECT_EQ(env.State().position, Float32(-0.5 + v));
  EXPECT_EQ(env.State().velocity, 0.00057315698359161615);
  EXPECT_EQ(env.State().position, -0.49942684173583984);
  EXPECT_DOUBLE_EQ(s.reward, -0.1 * 0.25);
  EXPECT_FALSE(s.terminated);
  EXPECT_EQ(s.observation[0], static_cast<float>(env.State().position));
}

TEST(MountainCarContinuousTest, RewardUsesTheUnclippedActionTheForceTheClippedOne) {
  MountainCarContinuous clipped;
  MountainCarContinuous wild;
  clipped.SetState({-0.5, 0.0});
  wild.SetState({-0.5, 0.0});
  const EnvStep a = clipped.Step(Force(1.0));
  const EnvStep b = wild.Step(Force(3.0));
  EXPECT_EQ(clipped.StateVector(), wild.StateVector());  // force = clamp(3, -1, 1) = 1
  EXPECT_DOUBLE_EQ(a.reward, -0.1);
  EXPECT_DOUBLE_EQ(b.reward, -0.9);  // -0.1 * 3^2
}

TEST(MountainCarContinuousTest, TheLeftWallStoresFloat32OfMinusOnePointTwo) {
  MountainCarContinuous env;
  env.SetState({-1.19, -0.06});
  env.Step(Force(-1.0));
  EXPECT_EQ(env.State().position, -1.2000000476837158);
  EXPECT_EQ(env.State().velocity, 0.0);
  // The next step starts from the float32 position (Python-float reference of the spec).
  env.Step(Force(1.0));
  EXPECT_EQ(env.State().position, -1.1962581872940063);
  EXPECT_EQ(env.State().velocity, 0.003741895779967308);
}

TEST(MountainCarContinuousTest, GoalTerminatesWithAHundredAndTruncationIsAt999) {
  MountainCarContinuous env;
  env.SetState({0.44, 0.02});
  const EnvStep goal = env.Step(Force(0.5));
  EXPECT_TRUE(goal.terminated);
  EXPECT_DOUBLE_EQ(goal.reward, 100.0 - 0.1 * 0.25);
  env.SetState({0.6, -0.001});  // past the goal but moving left
  EXPECT_FALSE(env.Step(Force(0.0)).terminated);
  EXPECT_GT(env.State().position, 0.45);
  EXPECT_LT(env.State().velocity, 0.0);
  env.SetState({-0.5, 0.0}, 998);
  const EnvStep last = env.Step(Force(0.0));
  EXPECT_TRUE(last.truncated);
  EXPECT_EQ(last.reward, 0.0);
}

TEST(MountainCarContinuousTest, RejectsNonFiniteOrWronglySizedActions) {
  MountainCarContinuous env;
  EXPECT_THROW(env.Step(Force(std::numeric_limits<double>::quiet_NaN())), std::invalid_argument);
  EXPECT_THROW(env.Step(Force(std::numeric_limits<double>::infinity())), std::invalid_argument);
  EXPECT_THROW(env.Step(Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

TEST(MountainCarContinuousTest, StateVectorRoundTripsAndResetIsFloat64) {
  MountainCarContinuous a;
  a.SetStateVector(Eigen::Vector2d(-0.3, 0.01));
  EXPECT_EQ(a.StateVector(), Eigen::Vector2d(-0.3, 0.01));  // used as given, not rounded
  EXPECT_THROW(a.SetStateVector(Eigen::VectorXd::Zero(1)), std::invalid_argument);
  math::Rng r1(3);
  math::Rng r2(3);
  MountainCarContinuous b;
  EXPECT_EQ(a.Reset(r1), b.Reset(r2));
  EXPECT_GE(a.State().position, -0.6);
  EXPECT_LT(a.State().position, -0.4);
  EXPECT_EQ(a.State().velocity, 0.0);
}

}  // namespace
}  // namespace swarm::core::envs
