// The safety shield on hand-worked cases: a choice predicted to collide is replaced by the
// best-valued safe action, a safe choice is kept, the disabled shield changes nothing, and when
// every action collides the one that collides last is taken.
#include "core/formation/safety_shield.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm::core::formation {
namespace {

// Actions: speed changes {-0.5, 0} x heading changes {-0.5, 0, +0.5} rad, so index
// 3 * s + h: 0..2 stop (v = 0 after clamping), 3 = right turn, 4 = straight, 5 = left turn.
ActionSet Actions() {
  config::ActionSetConfig a;
  a.speed_deltas_mps = {-0.5, 0.0};
  a.heading_deltas_rad = {-0.5, 0.0, 0.5};
  return ActionSet(a);
}

control::UnicycleLimits Limits() { return {0.5, 0.6}; }

// The consensus command of robot 0: straight on at full speed.
control::UnicycleCommand Straight() { return {0.5, 0.0}; }

// Robot 0 at the origin heading +x (standing: its command, not its velocity, is predicted), and
// one obstacle.
WorldSnapshot Scene(Eigen::Vector2d obstacle_p, Eigen::Vector2d obstacle_v) {
  WorldSnapshot s;
  s.bodies = {{0, BodyKind::kRobot, {0.0, 0.0}, {0.0, 0.0}, 0.0, 0.1},
              {1, BodyKind::kObstacle, obstacle_p, obstacle_v, 0.0, 0.1}};
  return s;
}

config::SafetyShieldConfig Shield(double horizon_s) { return {true, horizon_s, 0.05}; }

TEST(SafetyShieldTest, PredictsTheCommandsCollisionTime) {
  // An obstacle standing 0.75 m ahead: reach 0.25 m, so driving straight at 0.5 m/s the gap
  // closes in 1 s; stopped, never.
  const WorldSnapshot s = Scene({0.75, 0.0}, {0.0, 0.0});
  EXPECT_NEAR(PredictedCollisionTime(s, s.bodies[0], {0.5, 0.0}, 0.05), 1.0, 1e-12);
  EXPECT_TRUE(std::isinf(PredictedCollisionTime(s, s.bodies[0], {0.0, 0.0}, 0.05)));
  // Turned by 0.5 rad first: the path passes 0.75 sin(0.5) = 0.36 m > 0.25 m from it.
  EXPECT_TRUE(std::isinf(PredictedCollisionTime(s, s.bodies[0], {0.5, 0.5}, 0.05)));
}

TEST(SafetyShieldTest, ReplacesACollidingChoiceByTheBestValuedSafeAction) {
  const WorldSnapshot s = Scene({0.75, 0.0}, {0.0, 0.0});
  // The model prefers straight on (4), which collides at t = 1 s; next it likes the left turn
  // (5), then the right turn (3).
  Eigen::VectorXd values(6);
  values << -0.9, -0.8, -0.7, -0.3, 0.0, -0.2;
  const ShieldChoice c =
      ShieldAction(Shield(1.5), s, 0, Limits(), Straight(), Actions(), values, 4);
  EXPECT_TRUE(c.vetoed);
  EXPECT_EQ(c.action, 5);
  EXPECT_NEAR(c.chosen_collision_s, 0.5 / 0.5, 1e-12);  // the vetoed choice's contact: 1 s
  // A horizon shorter than the predicted collision keeps the choice.
  const ShieldChoice kept =
      ShieldAction(Shield(0.9), s, 0, Limits(), Straight(), Actions(), values, 4);
  EXPECT_FALSE(kept.vetoed);
  EXPECT_EQ(kept.action, 4);
  EXPECT_NEAR(kept.chosen_collision_s, 1.0, 1e-12);  // beyond the 0.9 s horizon
  // So does a disabled shield, and a safe choice.
  config::SafetyShieldConfig off = Shield(1.5);
  off.enabled = false;
  const ShieldChoice disabled = ShieldAction(off, s, 0, Limits(), Straight(), Actions(), values, 4);
  EXPECT_EQ(disabled.action, 4);
  EXPECT_TRUE(std::isinf(disabled.chosen_collision_s));
  const ShieldChoice safe =
      ShieldAction(Shield(1.5), s, 0, Limits(), Straight(), Actions(), values, 3);
  EXPECT_FALSE(safe.vetoed);
  EXPECT_EQ(safe.action, 3);
  EXPECT_TRUE(std::isinf(safe.chosen_collision_s));
}

TEST(SafetyShieldTest, WhenEveryActionCollidesTakesTheLatestCollision) {
  // An obstacle 0.35 m ahead coming at 1 m/s: every command, stopping included, meets it within
  // the 2 s horizon; stopping (0..2, relative speed 1 m/s) meets it last, at t = 0.1 s, and the
  // lowest such index wins the tie.
  const WorldSnapshot s = Scene({0.35, 0.0}, {-1.0, 0.0});
  Eigen::VectorXd values = Eigen::VectorXd::Zero(6);
  values[4] = 1.0;
  const ShieldChoice c =
      ShieldAction(Shield(2.0), s, 0, Limits(), Straight(), Actions(), values, 4);
  EXPECT_TRUE(c.vetoed);
  EXPECT_EQ(c.action, 0);
}

TEST(SafetyShieldTest, RejectsMismatchedValuesChoicesAndRobots) {
  const WorldSnapshot s = Scene({3.0, 0.0}, {0.0, 0.0});
  EXPECT_THROW(ShieldAction(Shield(1.0), s, 0, Limits(), Straight(), Actions(),
                            Eigen::VectorXd::Zero(5), 0),
               std::invalid_argument);
  EXPECT_THROW(ShieldAction(Shield(1.0), s, 0, Limits(), Straight(), Actions(),
                            Eigen::VectorXd::Zero(6), 6),
               std::invalid_argument);
  // A robot that is not a body of the snapshot.
  EXPECT_THROW(ShieldAction(Shield(1.0), s, 7, Limits(), Straight(), Actions(),
                            Eigen::VectorXd::Zero(6), 0),
               std::invalid_argument);
}

// Two teammates 0.32 m apart (centres; 0.07 m beyond the shield's reach of 0.25 m), both driving
// +x at 0.5 m/s in one formation whose slots match their places, the goal far ahead.
struct Teammates {
  config::ScenarioConfig scenario;
  ScenarioLayout layout;
  WorldSnapshot snapshot;
};

Teammates TwoAbreast(double y1, double goal_x = 20.0) {
  Teammates t;
  config::ScenarioConfig& s = t.scenario;
  s.unicycle = Limits();
  config::FormationConfig f;
  f.start_m = {0.0, 0.16};
  f.goal_m = {goal_x, 0.16};
  f.robots = {{{0.0, -0.16}, 0.1}, {{0.0, 0.16}, 0.1}};
  s.formations.push_back(f);
  t.layout = BuildLayout(s);
  t.snapshot.bodies = {{0, BodyKind::kRobot, {0.0, 0.0}, {0.5, 0.0}, 0.0, 0.1},
                       {1, BodyKind::kRobot, {0.0, y1}, {0.5, 0.0}, 0.0, 0.1}};
  t.snapshot.robots = {{0}, {1}};
  return t;
}

// The remaining collisions: two teammates turning into each other in the same tick.
// Robot 0's left turn alone (robot 1 kept at its velocity) reaches robot 1 only after 0.29 s,
// beyond this shield's 0.25 s; with robot 1 turning right in the same tick they meet within the
// tick (0.15 s). The forecast holds that command among robot 1's possible ones: vetoed.
TEST(SafetyShieldTest, CatchesTwoTeammatesTurningIntoEachOtherInOneTick) {
  const Teammates t = TwoAbreast(0.32);
  const ActionSet actions = Actions();
  const BodyForecast forecast = ForecastBodies(t.scenario, t.layout, t.snapshot, 0, actions);
  const control::UnicycleCommand left{0.5, 0.5};
  EXPECT_GT(PredictedCollisionTime(t.snapshot, t.snapshot.bodies[0], left, 0.05), 0.25);
  EXPECT_LT(PredictedCollisionTime(t.snapshot, t.snapshot.bodies[0], left, 0.05, forecast),
            t.scenario.dt_s);
  Eigen::VectorXd values(6);
  values << -0.9, -0.8, -0.7, -0.2, -0.1, 0.0;  // the model wants the left turn (5)
  const ShieldChoice old_rule =
      ShieldAction(Shield(0.25), t.snapshot, 0, Limits(), Straight(), actions, values, 5);
  EXPECT_FALSE(old_rule.vetoed);  // current velocities: missed
  const ShieldChoice with_intent = ShieldAction(Shield(0.25), t.snapshot, 0, Limits(), Straight(),
                                                actions, values, 5, &forecast);
  EXPECT_TRUE(with_intent.vetoed);
  // Straight on, the next best (4), is safe: robot 1's sharpest turn alone needs 0.29 s to reach
  // it, beyond the tick.
  EXPECT_EQ(with_intent.action, 4);
}

// A teammate out of its slot: robot 1 is 0.6 m from robot 0, its slot 0.32 m, and the goal is
// 1 m ahead (so the goal term does not drown the formation term of Eq. 13): its consensus command
// turns it towards robot 0 while its velocity is still parallel. Predicted at that command (the
// one it will send), robot 0 driving straight meets it within 3 s; at its velocity, never.
TEST(SafetyShieldTest, PredictsATeammateWithTheCommandItWillSend) {
  const Teammates t = TwoAbreast(0.6, 1.0);
  const ActionSet actions = Actions();
  const BodyForecast forecast = ForecastBodies(t.scenario, t.layout, t.snapshot, 0, actions);
  EXPECT_LT(forecast.v_mps[1].y(), -0.1);  // heading down, towards robot 0
  EXPECT_EQ(forecast.v_mps[0], t.snapshot.bodies[0].v_mps);  // itself: untouched
  const control::UnicycleCommand straight{0.5, 0.0};
  EXPECT_TRUE(std::isinf(PredictedCollisionTime(t.snapshot, t.snapshot.bodies[0], straight, 0.05)));
  EXPECT_LT(PredictedCollisionTime(t.snapshot, t.snapshot.bodies[0], straight, 0.05, forecast),
            3.0);
}

// The epistemic gate's fallback: with nothing near, every action is safe and the slowest,
// straightest one (stop, no turn: index 1) is the most conservative; with an obstacle closing
// from behind faster than the robot, stopping meets it first, so a moving action is taken, and
// its predicted collision is the latest of all.
TEST(SafetyShieldTest, ConservativeActionIsTheLatestCollisionThenTheSlowest) {
  const ActionSet actions = Actions();
  const WorldSnapshot far = Scene({5.0, 5.0}, {0.0, 0.0});
  EXPECT_EQ(ConservativeAction(Shield(1.0), far, 0, Limits(), Straight(), actions), 1);
  const WorldSnapshot rear = Scene({-0.75, 0.0}, {1.0, 0.0});
  const int a = ConservativeAction(Shield(3.0), rear, 0, Limits(), Straight(), actions);
  const control::UnicycleCommand u =
      control::CombineCommands(Limits(), Straight(), actions.Correction(a));
  EXPECT_GT(u.v_mps, 0.0);
  const double t = PredictedCollisionTime(rear, rear.bodies[0], u, 0.05);
  for (int b = 0; b < actions.Size(); ++b) {
    const control::UnicycleCommand ub =
        control::CombineCommands(Limits(), Straight(), actions.Correction(b));
    EXPECT_GE(std::min(t, 3.0), std::min(PredictedCollisionTime(rear, rear.bodies[0], ub, 0.05), 3.0));
  }
}

}  // namespace
}  // namespace swarm::core::formation
