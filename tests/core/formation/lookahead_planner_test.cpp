// The lookahead planner on hand-worked scenes: it keeps the consensus command when nothing is in
// its way, swerves round an oncoming obstacle instead of braking in its lane, reaches a goal
// beside a parked obstacle, goes round parked obstacles instead of standing behind them (only
// with detours), avoids a teammate at the velocity it drives now, keeps off the arena's walls,
// and refuses inputs that do not match.
#include "core/formation/lookahead_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace swarm::core::formation {
namespace {

// The Fig. 7 kinematics: dt 0.2 s, v_max 0.5 m/s, 0.2 pi per step, a walled 10 x 10 m arena.
config::ScenarioConfig Scenario() {
  config::ScenarioConfig s;
  s.dt_s = 0.2;
  s.unicycle = {0.5, 0.2 * std::numbers::pi};
  s.arena = {10.0, 10.0, true};
  s.goal_tolerance_m = 0.05;
  return s;
}

// Robot 0 at p heading psi (radius 0.1), then the given bodies.
WorldSnapshot Scene(Eigen::Vector2d p, double psi, std::vector<BodyState> others) {
  WorldSnapshot s;
  s.bodies.push_back({0, BodyKind::kRobot, p, {0.0, 0.0}, psi, 0.1});
  for (BodyState& b : others) {
    b.id = static_cast<int>(s.bodies.size());
    s.bodies.push_back(b);
  }
  return s;
}

BodyState Obstacle(Eigen::Vector2d p, Eigen::Vector2d v, double radius) {
  return {0, BodyKind::kObstacle, p, v, 0.0, radius};
}

// Every body at its current velocity, no first-tick commands.
BodyForecast Current(const WorldSnapshot& s) {
  BodyForecast f;
  f.tick_s = 0.2;
  for (const BodyState& b : s.bodies) f.v_mps.push_back(b.v_mps);
  f.tick_v_mps.resize(s.bodies.size());
  return f;
}

const Eigen::Vector2d kFarGoal{4.5, 0.0};

TEST(LookaheadPlannerTest, KeepsTheConsensusCommandWhenNothingIsInItsWay) {
  // An obstacle behind the robot, driving away.
  const WorldSnapshot s = Scene({0.0, 0.0}, 0.0, {Obstacle({-2.0, 0.0}, {-0.4, 0.0}, 0.1)});
  const control::UnicycleCommand consensus{0.45, 0.1};
  const LookaheadPlan plan =
      PlanLookahead(Scenario(), s, 0, kFarGoal, {0.45, 0.05}, consensus, Current(s));
  EXPECT_EQ(plan.command.v_mps, consensus.v_mps);
  EXPECT_EQ(plan.command.dpsi_rad, consensus.dpsi_rad);
  EXPECT_TRUE(std::isinf(plan.contact_s));
}

TEST(LookaheadPlannerTest, SwervesRoundAnOncomingObstacleInsteadOfBraking) {
  // A 0.3 m obstacle 1.5 m ahead coming at 0.4 m/s (reach 0.45 m): driving on meets it at
  // (1.5 - 0.45) / 0.9 = 1.17 s, and standing still at (1.5 - 0.45) / 0.4 = 2.6 s, both within
  // the 3 s horizon. Only a turn out of its lane at speed clears it.
  const WorldSnapshot s = Scene({0.0, 0.0}, 0.0, {Obstacle({1.5, 0.0}, {-0.4, 0.0}, 0.3)});
  const LookaheadPlan plan =
      PlanLookahead(Scenario(), s, 0, kFarGoal, {0.5, 0.0}, {0.5, 0.0}, Current(s));
  EXPECT_TRUE(std::isinf(plan.contact_s));
  EXPECT_GT(plan.command.v_mps, 0.0);
  EXPECT_GT(std::abs(plan.command.dpsi_rad), 0.0);
  // The scene is symmetric; the first of the mirrored candidates wins, and it is the same one
  // every time (no state, no randomness).
  const LookaheadPlan again =
      PlanLookahead(Scenario(), s, 0, kFarGoal, {0.5, 0.0}, {0.5, 0.0}, Current(s));
  EXPECT_EQ(again.command.v_mps, plan.command.v_mps);
  EXPECT_EQ(again.command.dpsi_rad, plan.command.dpsi_rad);
}

TEST(LookaheadPlannerTest, ReachesAGoalBesideAParkedObstacle) {
  // The goal is 0.1 m ahead; an obstacle is parked 0.02 m of clearance beyond it. At 0.2 m/s the
  // robot is 0.08 m on after two ticks, within the 0.05 m tolerance: it arrives and stops, at
  // 0.24 m from the obstacle's centre (clearance 0.04 m). Held for 3 s the command would run into
  // the obstacle; and with the 0.05 m margin, stopping at 0.04 m of clearance would count as
  // contact. The world's arrival rule and the zero margin at rest keep the consensus command.
  const WorldSnapshot s = Scene({0.0, 0.0}, 0.0, {Obstacle({0.32, 0.0}, {0.0, 0.0}, 0.1)});
  const control::UnicycleCommand consensus{0.2, 0.0};
  const LookaheadPlan plan =
      PlanLookahead(Scenario(), s, 0, {0.1, 0.0}, {0.2, 0.0}, consensus, Current(s));
  EXPECT_EQ(plan.command.v_mps, consensus.v_mps);
  EXPECT_EQ(plan.command.dpsi_rad, consensus.dpsi_rad);
  // The same obstacle still moving (slowly, away): the margin applies, and the robot may not
  // come within 0.05 m of clearance, so the consensus command is not kept.
  const WorldSnapshot moving =
      Scene({0.0, 0.0}, 0.0, {Obstacle({0.32, 0.0}, {1e-3, 0.0}, 0.1)});
  const LookaheadPlan careful =
      PlanLookahead(Scenario(), moving, 0, {0.1, 0.0}, {0.2, 0.0}, consensus, Current(moving));
  EXPECT_FALSE(careful.command.v_mps == consensus.v_mps &&
               careful.command.dpsi_rad == consensus.dpsi_rad);
}

TEST(LookaheadPlannerTest, GoesRoundParkedObstaclesInsteadOfStandingBehindThem) {
  // A robot stuck behind three parked 0.3 m obstacles (a scene seen in unseen/big_obstacles on a
  // validation seed): its reference point lies beyond them. Held at one heading for 3 s, every
  // way round ends further from that point than standing still; a detour that turns back towards
  // it part-way does not.
  const WorldSnapshot s = Scene({-4.05, 0.48}, -0.4,
                                {Obstacle({-3.49, -0.69}, {0.0, 0.0}, 0.3),
                                 Obstacle({-3.67, -0.06}, {0.0, 0.0}, 0.3),
                                 Obstacle({-3.60, 0.78}, {0.0, 0.0}, 0.3)});
  const Eigen::Vector2d v_c{0.5, 0.0};
  const control::UnicycleCommand consensus{0.5, 0.4};
  config::ScenarioConfig with = Scenario();
  const LookaheadPlan detour = PlanLookahead(with, s, 0, kFarGoal, v_c, consensus, Current(s));
  EXPECT_GT(detour.command.v_mps, 0.0);
  EXPECT_TRUE(std::isinf(detour.contact_s));
  config::ScenarioConfig without = Scenario();
  without.lookahead.detour_switches = 0;
  const LookaheadPlan held = PlanLookahead(without, s, 0, kFarGoal, v_c, consensus, Current(s));
  EXPECT_EQ(held.command.v_mps, 0.0);
  EXPECT_LT(detour.cost_m, held.cost_m);
}

TEST(LookaheadPlannerTest, AvoidsATeammateAtTheVelocityItDrivesNow) {
  // A teammate 0.6 m ahead and 0.6 m to the right drives across the robot's path at 0.5 m/s; its
  // consensus command (the forecast) says it stands. Driving on meets it within the teammate
  // horizon of 1 s, so the consensus command is not kept; with the teammate standing, it is.
  const BodyState teammate{0, BodyKind::kRobot, {0.6, -0.6}, {0.0, 0.5}, 0.0, 0.1};
  WorldSnapshot s = Scene({0.0, 0.0}, 0.0, {teammate});
  BodyForecast f = Current(s);
  f.v_mps[1] = Eigen::Vector2d::Zero();
  const control::UnicycleCommand consensus{0.5, 0.0};
  const LookaheadPlan plan = PlanLookahead(Scenario(), s, 0, kFarGoal, {0.5, 0.0}, consensus, f);
  EXPECT_FALSE(plan.command.v_mps == consensus.v_mps && plan.command.dpsi_rad == 0.0);
  EXPECT_TRUE(std::isinf(plan.contact_s));
  s.bodies[1].v_mps = Eigen::Vector2d::Zero();
  const LookaheadPlan standing =
      PlanLookahead(Scenario(), s, 0, kFarGoal, {0.5, 0.0}, consensus, Current(s));
  EXPECT_EQ(standing.command.v_mps, consensus.v_mps);
  EXPECT_EQ(standing.command.dpsi_rad, consensus.dpsi_rad);
}

TEST(LookaheadPlannerTest, KeepsOffTheArenaWalls) {
  // 0.3 m from the east wall (x = 5 m), heading into it, with a consensus velocity that points
  // through it: driving on touches the wall within the first tick's reach (0.15 m).
  const WorldSnapshot s = Scene({4.7, 0.0}, 0.0, {});
  const LookaheadPlan plan =
      PlanLookahead(Scenario(), s, 0, {6.0, 0.0}, {0.5, 0.0}, {0.5, 0.0}, Current(s));
  EXPECT_TRUE(std::isinf(plan.contact_s));
  const Eigen::Vector2d next =
      s.bodies[0].p_m + 0.2 * control::HeadingVelocity(plan.command.dpsi_rad, plan.command.v_mps);
  EXPECT_LE(next.x(), 5.0 - 0.1 - 0.05);
  // Without walls the consensus command stands.
  config::ScenarioConfig open = Scenario();
  open.arena.walls = false;
  const LookaheadPlan free =
      PlanLookahead(open, s, 0, {6.0, 0.0}, {0.5, 0.0}, {0.5, 0.0}, Current(s));
  EXPECT_EQ(free.command.v_mps, 0.5);
}

TEST(LookaheadPlannerTest, RefusesInputsThatDoNotMatch) {
  const WorldSnapshot s = Scene({0.0, 0.0}, 0.0, {Obstacle({1.0, 0.0}, {0.0, 0.0}, 0.1)});
  const config::ScenarioConfig c = Scenario();
  EXPECT_THROW(PlanLookahead(c, s, 1, kFarGoal, {0.5, 0.0}, {0.5, 0.0}, Current(s)),
               std::invalid_argument);  // an obstacle, not a robot
  EXPECT_THROW(PlanLookahead(c, s, 2, kFarGoal, {0.5, 0.0}, {0.5, 0.0}, Current(s)),
               std::invalid_argument);
  BodyForecast short_forecast = Current(s);
  short_forecast.v_mps.pop_back();
  EXPECT_THROW(PlanLookahead(c, s, 0, kFarGoal, {0.5, 0.0}, {0.5, 0.0}, short_forecast),
               std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::formation
