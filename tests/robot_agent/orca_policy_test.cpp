// The ORCA policy on a unicycle: no correction when nothing is near, dodging an oncoming obstacle,
// two ORCA robots and a robot and a wall never touching in closed loop, determinism, the
// parameters of scenario.orca.
#include "robot_agent/orca_policy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/control/unicycle.hpp"
#include "core/formation/layout.hpp"

namespace swarm::robot_agent {
namespace {

namespace cf = core::formation;
namespace cc = core::control;

// One formation of `robots` robots (radius 0.1) and `obstacles` obstacles in the default 10 x 10 m
// arena with walls, dt 0.2 s, v_max 0.5 m/s, max turn 0.2 pi.
core::config::ScenarioConfig Scenario(int robots, int obstacles) {
  core::config::ScenarioConfig s;
  for (int i = 0; i < robots; ++i) {
    core::config::FormationConfig f;
    f.robots.push_back({{0.0, 0.0}, 0.1});
    s.formations.push_back(f);
  }
  if (obstacles > 0) {
    s.obstacles.pattern = core::config::ObstaclePattern::kOpposite;
    s.obstacles.count = obstacles;
  }
  return s;
}

cf::BodyState Body(int id, cf::BodyKind kind, const Eigen::Vector2d& p, double heading,
                   double speed) {
  return {id, kind, p, cc::HeadingVelocity(heading, speed), heading, 0.1};
}

// The decision of robot `id` whose consensus velocity (Eq. 13) is `v_consensus`.
PolicyDecision DecideFor(OrcaPolicy& policy, const core::config::ScenarioConfig& s,
                         const cf::WorldSnapshot& snap, int id,
                         const Eigen::Vector2d& v_consensus) {
  const cf::ScenarioLayout layout = cf::BuildLayout(s);
  const cc::UnicycleCommand u =
      cc::CartesianToUnicycle(s.unicycle, snap.bodies[id].heading_rad, v_consensus);
  const PolicyInput input{snap, layout, s, id, v_consensus, u};
  core::math::Rng rng(1);
  return policy.Decide(input, rng);
}

// The command the robot executes (Eq. 14): consensus plus correction, clamped.
cc::UnicycleCommand Executed(const core::config::ScenarioConfig& s, const cf::BodyState& b,
                             const Eigen::Vector2d& v_consensus, const PolicyDecision& d) {
  const cc::UnicycleCommand u = cc::CartesianToUnicycle(s.unicycle, b.heading_rad, v_consensus);
  return cc::CombineCommands(s.unicycle, u, d.correction);
}

void StepBody(const core::config::ScenarioConfig& s, const cc::UnicycleCommand& u,
              cf::BodyState* b) {
  cc::UnicycleState state{b->p_m, b->heading_rad};
  cc::StepUnicycle(s.unicycle, u, s.dt_s, &state);
  b->p_m = state.p_m;
  b->heading_rad = state.psi_rad;
  b->v_mps = cc::HeadingVelocity(state.psi_rad, cc::Clamp(s.unicycle, u).v_mps);
}

TEST(OrcaPolicyTest, NothingAroundMeansNoCorrection) {
  const core::config::ScenarioConfig s = Scenario(1, 0);
  OrcaPolicy policy;
  for (const double heading : {0.0, 1.2, -2.5}) {
    cf::WorldSnapshot snap;
    snap.bodies.push_back(Body(0, cf::BodyKind::kRobot, {-1.0, 0.5}, heading, 0.3));
    for (const Eigen::Vector2d& v : {Eigen::Vector2d(1.5, 0.0), Eigen::Vector2d(0.1, -0.2)}) {
      const PolicyDecision d = DecideFor(policy, s, snap, 0, v);
      EXPECT_EQ(d.correction.v_mps, 0.0) << heading;
      EXPECT_EQ(d.correction.dpsi_rad, 0.0) << heading;
    }
  }
}

// scenario.orca is the policy's: an obstacle 4 m ahead, closing at 0.9 m/s, is within the 5 s
// horizon but beyond the default neighbour distance (3 m), so it is ignored; at 5 m it is avoided.
TEST(OrcaPolicyTest, ReadsItsParametersFromTheScenario) {
  core::config::ScenarioConfig s = Scenario(1, 1);
  OrcaPolicy policy;
  cf::WorldSnapshot snap;
  snap.bodies.push_back(Body(0, cf::BodyKind::kRobot, {-2.0, 0.0}, 0.0, 0.5));
  snap.bodies.push_back(Body(1, cf::BodyKind::kObstacle, {2.0, 0.02}, std::numbers::pi, 0.4));
  const PolicyDecision near = DecideFor(policy, s, snap, 0, {0.5, 0.0});
  EXPECT_EQ(near.correction.v_mps, 0.0);
  EXPECT_EQ(near.correction.dpsi_rad, 0.0);
  s.orca.neighbour_distance_m = 5.0;
  const PolicyDecision far = DecideFor(policy, s, snap, 0, {0.5, 0.0});
  EXPECT_LT(Executed(s, snap.bodies[0], {0.5, 0.0}, far).dpsi_rad, -0.01);
  s.orca.time_horizon_s = 0.0;
  EXPECT_THROW(DecideFor(policy, s, snap, 0, {0.5, 0.0}), std::invalid_argument);
}

TEST(OrcaPolicyTest, TurnsAwayFromAnOncomingObstacle) {
  const core::config::ScenarioConfig s = Scenario(1, 1);
  OrcaPolicy policy;
  cf::WorldSnapshot snap;
  snap.bodies.push_back(Body(0, cf::BodyKind::kRobot, {0.0, 0.0}, 0.0, 0.5));
  // Slightly left of the robot's line, driving straight at it.
  snap.bodies.push_back(Body(1, cf::BodyKind::kObstacle, {1.2, 0.02}, std::numbers::pi, 0.4));
  const PolicyDecision d = DecideFor(policy, s, snap, 0, {0.5, 0.0});
  const cc::UnicycleCommand u = Executed(s, snap.bodies[0], {0.5, 0.0}, d);
  EXPECT_LT(u.dpsi_rad, -0.1);  // turns right, away from the obstacle's side
  // Closed loop: the obstacle keeps driving, the robot keeps deciding; they never touch.
  double min_clearance = 1e9;
  for (int k = 0; k < 30; ++k) {
    const Eigen::Vector2d v_consensus = 0.5 * (Eigen::Vector2d(3.0, 0.0) - snap.bodies[0].p_m);
    const cc::UnicycleCommand c =
        Executed(s, snap.bodies[0], v_consensus, DecideFor(policy, s, snap, 0, v_consensus));
    StepBody(s, c, &snap.bodies[0]);
    snap.bodies[1].p_m += s.dt_s * snap.bodies[1].v_mps;
    min_clearance = std::min(min_clearance, (snap.bodies[0].p_m - snap.bodies[1].p_m).norm() - 0.2);
  }
  EXPECT_GT(min_clearance, 0.0);
}

TEST(OrcaPolicyTest, TwoOrcaRobotsSwappingPlacesNeverTouch) {
  const core::config::ScenarioConfig s = Scenario(2, 0);
  std::vector<OrcaPolicy> policies(2);
  cf::WorldSnapshot snap;
  snap.bodies.push_back(Body(0, cf::BodyKind::kRobot, {-1.5, 0.0}, 0.0, 0.0));
  snap.bodies.push_back(Body(1, cf::BodyKind::kRobot, {1.5, 0.0}, std::numbers::pi, 0.0));
  const Eigen::Vector2d goals[] = {{1.5, 0.0}, {-1.5, 0.0}};
  double min_clearance = 1e9;
  for (int k = 0; k < 150; ++k) {
    cc::UnicycleCommand c[2];
    for (int i = 0; i < 2; ++i) {  // every decision from the same snapshot
      const Eigen::Vector2d v = 0.5 * (goals[i] - snap.bodies[i].p_m);
      c[i] = Executed(s, snap.bodies[i], v, DecideFor(policies[i], s, snap, i, v));
    }
    for (int i = 0; i < 2; ++i) StepBody(s, c[i], &snap.bodies[i]);
    min_clearance = std::min(min_clearance, (snap.bodies[0].p_m - snap.bodies[1].p_m).norm() - 0.2);
  }
  EXPECT_GT(min_clearance, 0.0);
  for (int i = 0; i < 2; ++i) EXPECT_LT((snap.bodies[i].p_m - goals[i]).norm(), 0.05) << i;
}

TEST(OrcaPolicyTest, NeverDrivesIntoAWall) {
  const core::config::ScenarioConfig s = Scenario(1, 0);
  OrcaPolicy policy;
  cf::WorldSnapshot snap;
  snap.bodies.push_back(Body(0, cf::BodyKind::kRobot, {4.4, 1.0}, 0.3, 0.5));
  for (int k = 0; k < 40; ++k) {
    const Eigen::Vector2d v_consensus(2.0, 0.0);  // pulled straight through the wall at x = 5
    const cc::UnicycleCommand c =
        Executed(s, snap.bodies[0], v_consensus, DecideFor(policy, s, snap, 0, v_consensus));
    StepBody(s, c, &snap.bodies[0]);
    ASSERT_LE(snap.bodies[0].p_m.x(), 5.0 - 0.1) << "step " << k;
  }
  EXPECT_GT(snap.bodies[0].p_m.x(), 4.8);  // it still went as far as it could
}

TEST(OrcaPolicyTest, SameInputSameDecision) {
  const core::config::ScenarioConfig s = Scenario(2, 1);
  cf::WorldSnapshot snap;
  snap.bodies.push_back(Body(0, cf::BodyKind::kRobot, {0.0, 0.0}, 0.1, 0.4));
  snap.bodies.push_back(Body(1, cf::BodyKind::kRobot, {0.4, 0.3}, -0.2, 0.5));
  snap.bodies.push_back(Body(2, cf::BodyKind::kObstacle, {1.0, 0.1}, 3.0, 0.4));
  OrcaPolicy a;
  OrcaPolicy b;
  const PolicyDecision da = DecideFor(a, s, snap, 0, {0.5, 0.1});
  const PolicyDecision db = DecideFor(b, s, snap, 0, {0.5, 0.1});
  EXPECT_EQ(da.correction.v_mps, db.correction.v_mps);
  EXPECT_EQ(da.correction.dpsi_rad, db.correction.dpsi_rad);
  EXPECT_EQ(DecideFor(a, s, snap, 0, {0.5, 0.1}).correction.dpsi_rad, da.correction.dpsi_rad);
}

}  // namespace
}  // namespace swarm::robot_agent
