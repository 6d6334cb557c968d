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
  // A horizon shorter than the predicted collision keeps the choice.
  const ShieldChoice kept =
      ShieldAction(Shield(0.9), s, 0, Limits(), Straight(), Actions(), values, 4);
  EXPECT_FALSE(kept.vetoed);
  EXPECT_EQ(kept.action, 4);
  // So does a disabled shield, and a safe choice.
  config::SafetyShieldConfig off = Shield(1.5);
  off.enabled = false;
  EXPECT_EQ(ShieldAction(off, s, 0, Limits(), Straight(), Actions(), values, 4).action, 4);
  const ShieldChoice safe =
      ShieldAction(Shield(1.5), s, 0, Limits(), Straight(), Actions(), values, 3);
  EXPECT_FALSE(safe.vetoed);
  EXPECT_EQ(safe.action, 3);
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

}  // namespace
}  // namespace swarm::core::formation
