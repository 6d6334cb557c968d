// HalfCheetah-v4 (../shared/specs/envs.md): sizes, physical sanity, the reward against the
// state before and after a step, bit-identical replay from a saved state, seeded resets, the
// time limit and bad input.
#include "core/envs/half_cheetah.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/math/rng.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::envs {
namespace {

constexpr int kNq = HalfCheetah::kNq;

Eigen::VectorXd RandomAction(math::Rng& rng) {
  Eigen::VectorXd a(HalfCheetah::kActionDim);
  for (int i = 0; i < a.size(); ++i) a(i) = math::SampleUniform(-1.0, 1.0, rng);
  return a;
}

// An env after `steps` random steps from a seeded reset (a state with contacts and motion).
HalfCheetah Running(std::uint64_t seed, int steps) {
  HalfCheetah env;
  math::Rng rng(seed);
  env.Reset(rng);
  for (int k = 0; k < steps; ++k) env.Step(RandomAction(rng));
  return env;
}

TEST(HalfCheetahTest, SizesBoundsAndDt) {
  HalfCheetah env;
  EXPECT_EQ(HalfCheetah::kObsDim, 17);
  EXPECT_EQ(HalfCheetah::kActionDim, 6);
  EXPECT_EQ(HalfCheetah::kActionLow, -1.0);
  EXPECT_EQ(HalfCheetah::kActionHigh, 1.0);
  EXPECT_DOUBLE_EQ(env.Dt(), 0.05);
  math::Rng rng(3);
  EXPECT_EQ(env.Reset(rng).size(), 17);
  EXPECT_EQ(env.Step(Eigen::VectorXd::Zero(6)).observation.size(), 17);
  EXPECT_EQ(env.StateVector().size(), HalfCheetah::kStateDim);
}

TEST(HalfCheetahTest, ObservationIsQposWithoutRootxThenQvel) {
  const HalfCheetah env = Running(5, 10);
  const Eigen::VectorXd s = env.StateVector();
  const Eigen::VectorXf obs = env.Observation();
  for (int i = 0; i < kNq - 1; ++i) EXPECT_EQ(obs(i), static_cast<float>(s(1 + i))) << i;
  for (int i = 0; i < kNq; ++i) EXPECT_EQ(obs(kNq - 1 + i), static_cast<float>(s(kNq + i))) << i;
}

TEST(HalfCheetahTest, ZeroActionFromRestSettlesUnderGravity) {
  HalfCheetah env;  // MuJoCo's reset: all coordinates 0, the torso 0.7 m up, at rest
  const Eigen::VectorXd start = env.StateVector();
  EXPECT_EQ(start.head(2 * kNq), Eigen::VectorXd::Zero(2 * kNq));
  double lowest_rootz = 0.0;
  for (int k = 0; k < 200; ++k) {  // 10 s
    const EnvStep s = env.Step(Eigen::VectorXd::Zero(6));
    ASSERT_TRUE(s.observation.allFinite()) << k;
    ASSERT_TRUE(std::isfinite(s.reward)) << k;
    lowest_rootz = std::min(lowest_rootz, env.StateVector()(1));
  }
  const Eigen::VectorXd end = env.StateVector();
  // Measured: it drops 0.13 m onto its feet, pitches by 0.05 rad and stays there.
  EXPECT_LT(lowest_rootz, -0.05);     // it fell onto its feet ...
  EXPECT_GT(lowest_rootz, -0.25);     // ... without sinking into the floor
  EXPECT_LT(end(1), -0.05);
  EXPECT_LT(std::abs(end(2)), 0.3);   // not tipped over
  EXPECT_LT(std::abs(end(0)), 0.1);   // no drift along x without torque
  EXPECT_LT(end.segment(kNq, kNq).cwiseAbs().maxCoeff(), 1e-3);  // at rest again
}

TEST(HalfCheetahTest, RewardIsForwardVelocityMinusControlCost) {
  HalfCheetah env = Running(11, 30);
  math::Rng rng(12);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd action = RandomAction(rng);
    const double x_before = env.StateVector()(0);
    const EnvStep s = env.Step(action);
    const double x_after = env.StateVector()(0);
    const double cost = 0.1 * (action.array() * action.array()).sum();
    EXPECT_NEAR(s.reward, (x_after - x_before) / 0.05 - cost, 1e-12) << k;
    EXPECT_FALSE(s.terminated);
  }
}

TEST(HalfCheetahTest, OutOfBoxCommandsAreClampedInTheDynamicsButChargedInFull) {
  HalfCheetah a = Running(21, 15);
  HalfCheetah b = a;
  Eigen::VectorXd big(6), clamped(6);
  big << 3.0, -2.0, 0.5, 1.5, -1.0, 0.0;
  clamped << 1.0, -1.0, 0.5, 1.0, -1.0, 0.0;
  const double x_before = a.StateVector()(0);
  const EnvStep sa = a.Step(big);
  const EnvStep sb = b.Step(clamped);
  EXPECT_EQ(a.StateVector(), b.StateVector());
  const double velocity = (a.StateVector()(0) - x_before) / 0.05;
  EXPECT_NEAR(sa.reward, velocity - 0.1 * big.squaredNorm(), 1e-12);
  EXPECT_NEAR(sa.reward - sb.reward, -0.1 * (big.squaredNorm() - clamped.squaredNorm()), 1e-12);
}

TEST(HalfCheetahTest, SavedStateReplaysAStepBitForBit) {
  HalfCheetah original = Running(31, 40);
  const Eigen::VectorXd saved = original.StateVector();
  HalfCheetah restored;
  restored.SetStateVector(saved, original.Steps());
  EXPECT_EQ(restored.StateVector(), saved);
  math::Rng rng(32);
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd action = RandomAction(rng);
    const EnvStep so = original.Step(action);
    const EnvStep sr = restored.Step(action);
    ASSERT_EQ(original.StateVector(), restored.StateVector()) << k;
    EXPECT_EQ(so.observation, sr.observation) << k;
    EXPECT_EQ(so.reward, sr.reward) << k;
  }
  // A copy simulates on its own data: stepping it leaves the original alone.
  HalfCheetah copy = original;
  const Eigen::VectorXd before = original.StateVector();
  copy.Step(Eigen::VectorXd::Constant(6, 1.0));
  EXPECT_EQ(original.StateVector(), before);
  EXPECT_NE(copy.StateVector(), before);
}

TEST(HalfCheetahTest, ResetIsSeededAndNoisyWithinTheScale) {
  HalfCheetah a, b, c;
  math::Rng ra(7), rb(7), rc(8);
  EXPECT_EQ(a.Reset(ra), b.Reset(rb));
  EXPECT_EQ(a.StateVector(), b.StateVector());
  c.Reset(rc);
  EXPECT_NE(a.StateVector(), c.StateVector());
  for (const HalfCheetah* env : {&a, &c}) {
    const Eigen::VectorXd s = env->StateVector();
    EXPECT_LT(s.head(kNq).cwiseAbs().maxCoeff(), 0.1);    // qpos0 = 0 plus U[-0.1, 0.1)
    EXPECT_GT(s.head(kNq).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LT(s.segment(kNq, kNq).cwiseAbs().maxCoeff(), 0.6);  // 0.1 N(0, 1): 6 sigma
    EXPECT_GT(s.segment(kNq, kNq).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(env->Steps(), 0);
  }
  // A reset after an episode returns to the same distribution, the same draws for the same seed.
  HalfCheetah used = Running(9, 50);
  math::Rng again(7);
  used.Reset(again);
  EXPECT_EQ(used.StateVector(), a.StateVector());
}

TEST(HalfCheetahTest, TruncatesOnTheThousandthStepAndNeverTerminates) {
  HalfCheetah env;
  math::Rng rng(41);
  env.Reset(rng);
  for (int k = 1; k <= 1000; ++k) {
    const EnvStep s = env.Step(RandomAction(rng));
    ASSERT_FALSE(s.terminated) << k;
    ASSERT_EQ(s.truncated, k == 1000) << k;
  }
  env.SetStateVector(env.StateVector(), 998);
  EXPECT_FALSE(env.Step(Eigen::VectorXd::Zero(6)).truncated);
  EXPECT_TRUE(env.Step(Eigen::VectorXd::Zero(6)).truncated);
}

TEST(HalfCheetahTest, BadActionsAndStatesAreRejected) {
  HalfCheetah env;
  const Eigen::VectorXd before = env.StateVector();
  EXPECT_THROW(env.Step(Eigen::VectorXd::Zero(5)), std::invalid_argument);
  EXPECT_THROW(env.Step(Eigen::VectorXd::Zero(7)), std::invalid_argument);
  Eigen::VectorXd nan_action = Eigen::VectorXd::Zero(6);
  nan_action(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(env.Step(nan_action), std::invalid_argument);
  nan_action(2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(env.Step(nan_action), std::invalid_argument);
  EXPECT_THROW(env.SetStateVector(Eigen::VectorXd::Zero(18)), std::invalid_argument);
  Eigen::VectorXd bad_state = before;
  bad_state(4) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(env.SetStateVector(bad_state), std::invalid_argument);
  EXPECT_THROW(env.SetStateVector(before, -1), std::invalid_argument);
  EXPECT_EQ(env.StateVector(), before);  // nothing applied
  EXPECT_EQ(env.Steps(), 0);
  try {
    env.Step(Eigen::VectorXd::Zero(5));
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "HalfCheetah: the action must be 6 finite numbers, got 5");
  }
}

}  // namespace
}  // namespace swarm::core::envs
