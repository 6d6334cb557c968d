// MountainCar-v0 against hand-worked steps of Gymnasium's formulas (../shared/specs/envs.md).
#include "core/envs/mountain_car.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm::core::envs {
namespace {

TEST(MountainCarTest, OneStepMatchesTheFormulas) {
  MountainCar env;
  env.SetState({-0.5, 0.0});
  const EnvStep s = env.Step(2);  // accelerate right
  // v = 0 + ((2 - 1) 0.001 + cos(-1.5) (-0.0025)), cos(1.5) = 0.0707372016677029...;
  // p = -0.5 + v.
  const double v = 0.001 + 0.070737201667702906 * -0.0025;
  EXPECT_DOUBLE_EQ(env.State().velocity, v);
  EXPECT_DOUBLE_EQ(env.State().position, -0.5 + v);
  // Bit for bit (the spec's formula with Python floats).
  EXPECT_EQ(env.State().velocity, 0.00082315699583074275);
  EXPECT_EQ(env.State().position, -0.49917684300416926);
  EXPECT_EQ(s.reward, -1.0);
  EXPECT_FALSE(s.terminated);
  EXPECT_FALSE(s.truncated);
  EXPECT_EQ(s.observation[0], static_cast<float>(env.State().position));
  EXPECT_EQ(s.observation[1], static_cast<float>(env.State().velocity));
}

TEST(MountainCarTest, NoPushOnlyGravity) {
  MountainCar env;
  env.SetState({0.0, 0.0});
  env.Step(1);  // (1 - 1) 0.001 = 0; cos(0) = 1: v = -0.0025
  EXPECT_EQ(env.State().velocity, -0.0025);
  EXPECT_EQ(env.State().position, -0.0025);
}

TEST(MountainCarTest, VelocityIsClampedAndTheGoalTerminates) {
  MountainCar env;
  env.SetState({0.43, 0.07});
  const EnvStep s = env.Step(2);  // v = 0.07 + 0.0008... -> clamped to 0.07; p = 0.43 + 0.07
  EXPECT_EQ(env.State().velocity, 0.07);
  EXPECT_EQ(env.State().position, 0.5);  // exactly the goal: p >= 0.5 and v >= 0
  EXPECT_TRUE(s.terminated);
  EXPECT_EQ(s.reward, -1.0);  // the terminating step is rewarded -1 too
  // Past the goal but moving left: not terminated.
  env.SetState({0.6, -0.001});
  EXPECT_FALSE(env.Step(0).terminated);
  EXPECT_GT(env.State().position, 0.5);
  EXPECT_LT(env.State().velocity, 0.0);
  env.SetState({-0.2, -0.07});
  env.Step(0);
  EXPECT_EQ(env.State().velocity, -0.07);
}

TEST(MountainCarTest, TheLeftWallStopsTheCarTheRightEndDoesNot) {
  MountainCar env;
  env.SetState({-1.19, -0.05});
  env.Step(0);
  EXPECT_EQ(env.State().position, -1.2);
  EXPECT_EQ(env.State().velocity, 0.0);
  // Clamped at the right end, the car keeps its speed (no wall there).
  env.SetState({0.59, 0.07});
  env.Step(2);
  EXPECT_EQ(env.State().position, 0.6);
  EXPECT_EQ(env.State().velocity, 0.07);
}

TEST(MountainCarTest, TruncatesAt200StepsAndRejectsBadActions) {
  MountainCar env;
  env.SetState({-0.5, 0.0}, 199);
  const EnvStep last = env.Step(1);
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
  EXPECT_THROW(env.Step(3), std::invalid_argument);
  EXPECT_THROW(env.Step(-1), std::invalid_argument);
}

TEST(MountainCarTest, StateVectorRoundTripsAndResetStartsAtRest) {
  MountainCar a;
  a.SetStateVector(Eigen::Vector2d(-0.3, 0.01));
  EXPECT_EQ(a.State().position, -0.3);
  EXPECT_EQ(a.State().velocity, 0.01);
  EXPECT_EQ(a.StateVector(), Eigen::Vector2d(-0.3, 0.01));
  EXPECT_THROW(a.SetStateVector(Eigen::VectorXd::Zero(4)), std::invalid_argument);
  math::Rng rng(3);
  for (int k = 0; k < 100; ++k) {
    a.Reset(rng);
    EXPECT_GE(a.State().position, -0.6);
    EXPECT_LT(a.State().position, -0.4);
    EXPECT_EQ(a.State().velocity, 0.0);
    EXPECT_EQ(a.Steps(), 0);
  }
}

}  // namespace
}  // namespace swarm::core::envs
