// LunarLander-v2 on Box2D 2.4: the behaviour and the reward scale of Gymnasium's env (numbers
// cannot match across Box2D versions): the reset state and its shaping, the reward formula of a
// step, the engines' effects, a do-nothing crash, leg contacts worth +10 each, and a
// hand-written PD controller that lands.
#include "core/envs/lunar_lander.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::core::envs {
namespace {

constexpr double kW = 20.0;
constexpr double kH = 400.0 / 30.0;

// Field indices in kStateFields.
constexpr int kLanderX = 11;
constexpr int kLanderY = 12;
constexpr int kLanderAngle = 13;
constexpr int kLanderVx = 14;
constexpr int kLanderVy = 15;
constexpr int kLanderOmega = 16;
constexpr int kLeg0Contact = 29;
constexpr int kPrevShaping = 32;

// Gymnasium's shaping, computed here from the state vector.
double ShapingFromState(const Eigen::VectorXd& v) {
  const double s0 = (v(kLanderX) - kW / 2) / (kW / 2);
  const double s1 = (v(kLanderY) - (kH / 4 + 18.0 / 30.0)) / (kH / 2);
  const double s2 = v(kLanderVx) * (kW / 2) / 50.0;
  const double s3 = v(kLanderVy) * (kH / 2) / 50.0;
  return -100 * std::sqrt(s0 * s0 + s1 * s1) - 100 * std::sqrt(s2 * s2 + s3 * s3) -
         100 * std::abs(v(kLanderAngle)) + 10 * v(kLeg0Contact) + 10 * v(kLeg0Contact + 1);
}

// A PD controller written from the description of Gymnasium's heuristic: lean toward the pad
// (target angle from the horizontal offset and speed), hold a target altitude that shrinks as
// the lander centres; fire the main engine when the altitude error dominates, the side engines
// to correct the angle; once a leg touches, only brake the descent.
int PdController(const Eigen::VectorXf& s) {
  const double angle_target = std::clamp(0.5 * s(0) + 1.0 * s(2), -0.4, 0.4);
  const double altitude_target = 0.55 * std::abs(s(0));
  double angle_push = 0.5 * (angle_target - s(4)) - 1.0 * s(5);
  double altitude_push = 0.5 * (altitude_target - s(1)) - 0.5 * s(3);
  if (s(6) > 0.0f || s(7) > 0.0f) {
    angle_push = 0.0;
    altitude_push = -0.5 * s(3);
  }
  if (altitude_push > std::abs(angle_push) && altitude_push > 0.05) return 2;
  if (angle_push < -0.05) return 3;
  if (angle_push > 0.05) return 1;
  return 0;
}

struct Episode {
  double ret{0.0};
  int length{0};
  double last_reward{0.0};
  bool terminated{false};
  double first_contact_reward{0.0};  // reward of the first step with a leg contact
  int first_contact_legs{0};          // legs touching on that step
  double first_contact_gap{0.0};      // shaping minus the shaping without the contact terms
};

template <typename Policy>
Episode RunEpisode(LunarLander& env, Policy policy) {
  Episode e;
  Eigen::VectorXf obs = env.Observation();
  bool touched = false;
  for (;;) {
    const EnvStep s = env.Step(policy(obs));
    e.ret += s.reward;
    ++e.length;
    if (!touched && (s.observation(6) > 0.0f || s.observation(7) > 0.0f)) {
      touched = true;
      e.first_contact_reward = s.reward;
      e.first_contact_legs = (s.observation(6) > 0.0f) + (s.observation(7) > 0.0f);
      Eigen::VectorXd no_legs = env.StateVector();
      no_legs(kLeg0Contact) = 0.0;
      no_legs(kLeg0Contact + 1) = 0.0;
      e.first_contact_gap = env.Shaping() - ShapingFromState(no_legs);
    }
    obs = s.observation;
    if (s.terminated || s.truncated) {
      e.last_reward = s.reward;
      e.terminated = s.terminated;
      return e;
    }
  }
}

TEST(LunarLanderTest, ResetStartsHighAboveThePadAndSetsTheFirstShaping) {
  LunarLander env;
  math::Rng rng(1);
  const Eigen::VectorXf obs = env.Reset(rng);
  ASSERT_EQ(obs.size(), 8);
  EXPECT_EQ(env.Steps(), 0);
  EXPECT_NEAR(obs(0), 0.0f, 0.01f);                                   // x = W/2
  EXPECT_NEAR(obs(1), (kH - (kH / 4 + 0.6)) / (kH / 2), 0.02);        // y = H
  EXPECT_EQ(obs(6), 0.0f);
  EXPECT_EQ(obs(7), 0.0f);
  const Eigen::VectorXd v = env.StateVector();
  EXPECT_NEAR(env.Shaping(), ShapingFromState(v), 1e-9);
  EXPECT_EQ(v(kPrevShaping), env.Shaping());
  // The initial shaping is about -100 * 1.41 (altitude) minus a speed term from the push.
  EXPECT_LT(env.Shaping(), -130.0);
  EXPECT_GT(env.Shaping(), -200.0);
  // The terrain: the helipad chunks (x = 8, 10, 12) sit at 0.99 H/4 (0.33 is not 1/3).
  for (int i : {4, 5, 6}) EXPECT_NEAR(v(i), 0.99 * kH / 4, 1e-12) << i;

  LunarLander again;
  math::Rng rng2(1);
  EXPECT_EQ(again.Reset(rng2), obs);
  EXPECT_EQ(again.StateVector(), v);
}

TEST(LunarLanderTest, AStepsRewardIsTheShapingDifferenceMinusTheFuel) {
  LunarLander env;
  math::Rng rng(2);
  env.Reset(rng);
  for (int action : {0, 2, 1, 3}) {
    const double before = env.Shaping();
    const EnvStep s = env.Step(action);
    const double fuel = action == 2 ? 0.3 : (action == 0 ? 0.0 : 0.03);
    EXPECT_NEAR(s.reward, env.Shaping() - before - fuel, 1e-9) << action;
    EXPECT_FALSE(s.terminated);
  }
}

TEST(LunarLanderTest, TheMainEngineSlowsTheDescentAndTheSideEnginesTurn) {
  LunarLander base;
  math::Rng rng(3);
  base.Reset(rng);
  // From rest (the random push removed), so gravity alone sets the coasting descent.
  Eigen::VectorXd rest = base.StateVector();
  for (int body = 0; body < 3; ++body) {
    for (int k = 3; k < 6; ++k) rest(kLanderX + 6 * body + k) = 0.0;
  }
  base.SetStateVector(rest);
  LunarLander coast = base;
  LunarLander thrust = base;
  LunarLander left = base;
  LunarLander right = base;
  for (int k = 0; k < 15; ++k) {
    coast.Step(0);
    thrust.Step(2);
    left.Step(1);
    right.Step(3);
  }
  const Eigen::VectorXd c = coast.StateVector();
  EXPECT_LT(c(kLanderVy), -2.0);  // falling
  EXPECT_GT(thrust.StateVector()(kLanderVy), c(kLanderVy) + 1.0);
  EXPECT_GT(left.StateVector()(kLanderOmega), c(kLanderOmega) + 0.1);
  EXPECT_LT(right.StateVector()(kLanderOmega), c(kLanderOmega) - 0.1);
}

TEST(LunarLanderTest, DoingNothingCrashesWithTheMinus100Terminal) {
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    LunarLander env;
    math::Rng rng(seed);
    env.Reset(rng);
    const Episode e = RunEpisode(env, [](const Eigen::VectorXf&) { return 0; });
    EXPECT_TRUE(e.terminated) << seed;
    EXPECT_EQ(e.last_reward, -100.0) << seed;
    EXPECT_LT(e.length, 200) << seed;
    EXPECT_LT(e.ret, -100.0) << seed;
  }
}

TEST(LunarLanderTest, APdControllerLandsInMostSeedsAndLegContactsAreWorth10Each) {
  // Measured on seeds 100-119: 19 landings (+100, asleep) with returns 234-301, one crash
  // (return 1.2); episodes of 184-343 steps.
  int landed = 0;
  int above_200 = 0;
  double total = 0.0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    LunarLander env;
    math::Rng rng(100 + seed);
    env.Reset(rng);
    const Episode e = RunEpisode(env, PdController);
    total += e.ret;
    above_200 += e.ret > 200.0;
    EXPECT_LT(e.length, LunarLander::kMaxSteps) << seed;
    EXPECT_GE(e.first_contact_legs, 1) << seed;
    // Each touching leg adds exactly 10 to the shaping.
    EXPECT_NEAR(e.first_contact_gap, 10.0 * e.first_contact_legs, 1e-9) << seed;
    if (e.terminated && e.last_reward == 100.0) {
      ++landed;
      // The touchdown step's reward carries the +10, far more than one step of motion changes.
      EXPECT_GT(e.first_contact_reward, 5.0) << seed;
    }
  }
  EXPECT_GE(landed, 15);
  EXPECT_GE(above_200, 15);
  EXPECT_GT(total / 20, 200.0);
}

TEST(LunarLanderTest, AStateRoundTripsAndARunFromAStateIsDeterministic) {
  LunarLander env;
  math::Rng rng(4);
  env.Reset(rng);
  for (int k = 0; k < 10; ++k) env.Step(k % 4);
  const Eigen::VectorXd v = env.StateVector();
  LunarLander a;
  a.SetStateVector(v);
  EXPECT_EQ(a.StateVector(), v);
  LunarLander b;
  b.SetStateVector(v, 7);
  EXPECT_EQ(b.Steps(), 7);
  for (int k = 0; k < 30; ++k) {
    const EnvStep sa = a.Step(k % 3);
    const EnvStep sb = b.Step(k % 3);
    const EnvStep se = env.Step(k % 3);
    ASSERT_EQ(sa.observation, sb.observation) << k;
    ASSERT_EQ(sa.reward, sb.reward) << k;
    // The original carries Box2D's warm-start impulses, the rebuilt world does not: close only.
    ASSERT_LT((sa.observation - se.observation).cwiseAbs().maxCoeff(), 0.05f) << k;
  }
  EXPECT_EQ(b.Steps(), 37);
}

TEST(LunarLanderTest, BadInputIsRejected) {
  LunarLander env;
  EXPECT_THROW(env.Step(0), std::logic_error);
  math::Rng rng(5);
  env.Reset(rng);
  EXPECT_THROW(env.Step(4), std::invalid_argument);
  EXPECT_THROW(env.Step(-1), std::invalid_argument);
  const Eigen::VectorXd good = env.StateVector();
  EXPECT_THROW(env.SetStateVector(good.head(10)), std::invalid_argument);
  Eigen::VectorXd bad = good;
  bad(kLanderX) = std::nan("");
  EXPECT_THROW(env.SetStateVector(bad), std::invalid_argument);
  bad = good;
  bad(kLeg0Contact) = 0.5;
  EXPECT_THROW(env.SetStateVector(bad), std::invalid_argument);
  bad = good;
  bad(33) = -1.0;  // noise_seed
  EXPECT_THROW(env.SetStateVector(bad), std::invalid_argument);
  EXPECT_THROW(env.SetStateVector(good, -1), std::invalid_argument);
  EXPECT_EQ(env.StateVector(), good);  // unchanged
}

}  // namespace
}  // namespace swarm::core::envs
