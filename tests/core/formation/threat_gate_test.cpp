// The threat gate on hand-worked cases: closest approach within the horizon, bodies moving away,
// beyond the horizon, passing wide, standing within the margin.
#include "core/formation/threat_gate.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swarm::core::formation {
namespace {

// Robot 0 at the origin driving +x at 0.5 m/s, radius 0.1.
BodyState Robot() { return {0, BodyKind::kRobot, {0.0, 0.0}, {0.5, 0.0}, 0.0, 0.1}; }

BodyState Obstacle(Eigen::Vector2d p, Eigen::Vector2d v) {
  return {1, BodyKind::kObstacle, p, v, 0.0, 0.1};
}

WorldSnapshot Scene(const BodyState& other) {
  WorldSnapshot s;
  s.bodies = {Robot(), other};
  return s;
}

config::ThreatGateConfig Gate(double horizon_s, double margin_m) {
  return {true, horizon_s, margin_m, 0.0, false};
}

TEST(ThreatGateTest, HeadOnWithinTheHorizonIsAThreat) {
  // 2 m ahead, closing at 1 m/s: they meet at t = 2 s, clearance 0 - 0.2 = -0.2 m.
  const BodyState o = Obstacle({2.0, 0.0}, {-0.5, 0.0});
  EXPECT_NEAR(ClosestApproachClearance(Robot(), o, 3.0), -0.2, 1e-12);
  EXPECT_TRUE(AnyThreat(Gate(3.0, 0.3), Scene(o), 0));
}

TEST(ThreatGateTest, HeadOnBeyondTheHorizonIsNot) {
  // The same body with a 1 s look-ahead: at t = 1 s it is still 1 m away, clearance 0.8 m.
  const BodyState o = Obstacle({2.0, 0.0}, {-0.5, 0.0});
  EXPECT_NEAR(ClosestApproachClearance(Robot(), o, 1.0), 0.8, 1e-12);
  EXPECT_FALSE(AnyThreat(Gate(1.0, 0.3), Scene(o), 0));
  // 1.5 s: 0.5 m apart, clearance exactly the margin, which is not below it.
  EXPECT_FALSE(AnyThreat(Gate(1.5, 0.3), Scene(o), 0));
  EXPECT_TRUE(AnyThreat(Gate(1.5, 0.31), Scene(o), 0));
}

TEST(ThreatGateTest, ABodyMovingAwayIsNot) {
  // 1 m ahead, moving +x at 1 m/s (faster than the robot): the distance only grows, so the
  // closest approach is now, clearance 0.8 m.
  const BodyState o = Obstacle({1.0, 0.0}, {1.0, 0.0});
  EXPECT_NEAR(ClosestApproachClearance(Robot(), o, 3.0), 0.8, 1e-12);
  EXPECT_FALSE(AnyThreat(Gate(3.0, 0.3), Scene(o), 0));
  // Behind the robot and moving away from it.
  EXPECT_FALSE(AnyThreat(Gate(3.0, 0.3), Scene(Obstacle({-0.6, 0.0}, {-0.4, 0.0})), 0));
}

TEST(ThreatGateTest, PassingWideIsAThreatOnlyWithAWiderMargin) {
  // 2 m ahead and 0.6 m to the side, closing at 1 m/s along x: closest at t = 2 s, 0.6 m apart,
  // clearance 0.4 m.
  const BodyState o = Obstacle({2.0, 0.6}, {-0.5, 0.0});
  EXPECT_NEAR(ClosestApproachClearance(Robot(), o, 3.0), 0.4, 1e-12);
  EXPECT_FALSE(AnyThreat(Gate(3.0, 0.3), Scene(o), 0));
  EXPECT_TRUE(AnyThreat(Gate(3.0, 0.5), Scene(o), 0));
}

TEST(ThreatGateTest, ABodyAlreadyWithinTheMarginIsAThreatWhateverItsMotion) {
  // Same velocity as the robot, 0.45 m ahead: clearance 0.25 m, now and always.
  const BodyState o = Obstacle({0.45, 0.0}, {0.5, 0.0});
  EXPECT_NEAR(ClosestApproachClearance(Robot(), o, 3.0), 0.25, 1e-12);
  EXPECT_TRUE(AnyThreat(Gate(3.0, 0.3), Scene(o), 0));
  // A formation neighbour 0.6 m to the side, same velocity: clearance 0.4 m, not a threat.
  BodyState mate = Robot();
  mate.id = 1;
  mate.p_m = {0.0, 0.6};
  EXPECT_FALSE(AnyThreat(Gate(3.0, 0.3), Scene(mate), 0));
}

TEST(ThreatGateTest, JudgesEveryOtherBodyAndNeverTheRobotItself) {
  WorldSnapshot s;
  s.bodies = {Robot()};
  EXPECT_FALSE(AnyThreat(Gate(3.0, 0.3), s, 0));  // alone, although it "overlaps" itself
  s.bodies.push_back(Obstacle({5.0, 5.0}, {0.0, 0.0}));
  BodyState far_threat = Obstacle({2.0, 0.0}, {-0.5, 0.0});
  far_threat.id = 2;
  s.bodies.push_back(far_threat);
  EXPECT_TRUE(AnyThreat(Gate(3.0, 0.3), s, 0));  // the second other body decides
  EXPECT_THROW(AnyThreat(Gate(3.0, 0.3), s, 3), std::invalid_argument);
}

TEST(ThreatGateTest, MovingOnlyJudgesAStandingBodyByItsClearanceNow) {
  // Standing 1.5 m ahead: the robot reaches it at t = 3 s (clearance -0.2 m), a threat; with
  // moving_only it is judged at t = 0 (clearance 1.3 m) and is not, until within the margin.
  config::ThreatGateConfig gate = Gate(3.0, 0.3);
  const BodyState standing = Obstacle({1.5, 0.0}, {0.0, 0.0});
  EXPECT_TRUE(AnyThreat(gate, Scene(standing), 0));
  gate.moving_only = true;
  EXPECT_FALSE(AnyThreat(gate, Scene(standing), 0));
  EXPECT_TRUE(AnyThreat(gate, Scene(Obstacle({0.45, 0.0}, {0.0, 0.0})), 0));
  EXPECT_TRUE(AnyThreat(gate, Scene(Obstacle({2.0, 0.0}, {-0.5, 0.0})), 0));  // moving: as before
}

TEST(ThreatGateTest, HoldKeepsTheGateOpenAfterTheLastThreat) {
  config::ThreatGateConfig config = Gate(3.0, 0.3);
  config.hold_s = 0.4;  // two ticks of 0.2 s
  ThreatGate gate(config, 0.2);
  auto at = [](int episode, int tick, bool threat) {
    WorldSnapshot s = Scene(threat ? Obstacle({2.0, 0.0}, {-0.5, 0.0})
                                   : Obstacle({-2.0, 0.0}, {-0.5, 0.0}));
    s.episode = episode;
    s.tick = tick;
    return s;
  };
  EXPECT_FALSE(gate.Open(at(0, 0, false), 0));  // no threat yet this episode
  EXPECT_TRUE(gate.Open(at(0, 1, true), 0));
  EXPECT_TRUE(gate.Open(at(0, 2, false), 0));   // held: 1 tick after the threat
  EXPECT_TRUE(gate.Open(at(0, 3, false), 0));   // held: 2 ticks
  EXPECT_FALSE(gate.Open(at(0, 4, false), 0));  // 3 ticks: closed
  EXPECT_FALSE(gate.Open(at(1, 2, false), 0));  // a new episode forgets the threat
  // Without a hold it closes at once; a disabled gate is always open.
  config.hold_s = 0.0;
  ThreatGate no_hold(config, 0.2);
  EXPECT_TRUE(no_hold.Open(at(0, 1, true), 0));
  EXPECT_FALSE(no_hold.Open(at(0, 2, false), 0));
  config.enabled = false;
  EXPECT_TRUE(ThreatGate(config, 0.2).Open(at(0, 0, false), 0));
  EXPECT_THROW(ThreatGate(config, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::formation
