#include "world_sim/world.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace swarm::world_sim {
namespace {

namespace cf = core::formation;

core::config::ScenarioConfig Scenario() {
  core::config::ScenarioConfig s;
  s.max_steps = 20;
  core::config::FormationConfig f;
  f.start_m = {-1.0, 0.0};
  f.goal_m = {1.0, 0.0};
  for (double y : {-0.3, 0.3}) f.robots.push_back({{0.0, y}, 0.1});
  s.formations.push_back(f);
  return s;
}

std::vector<cf::Command> Drive(const World& w, double v, double dpsi) {
  std::vector<cf::Command> c;
  for (int i = 0; i < w.Layout().robot_count; ++i) {
    c.push_back({i, w.Snapshot().tick, v, dpsi, -1, 0});
  }
  return c;
}

TEST(WorldTest, ResetPutsRobotsAtTheirStarts) {
  World w(Scenario(), 1);
  const cf::WorldSnapshot& s = w.Snapshot();
  EXPECT_EQ(s.tick, 0);
  ASSERT_EQ(s.bodies.size(), 2u);
  EXPECT_EQ(s.bodies[1].p_m, Eigen::Vector2d(-1.0, 0.3));
  EXPECT_EQ(s.bodies[1].v_mps, Eigen::Vector2d::Zero());
  EXPECT_EQ(s.end, cf::EpisodeEnd::kNone);
}

TEST(WorldTest, StepIntegratesClampedUnicyclesEq15) {
  World w(Scenario(), 1);
  w.Step(Drive(w, 10.0, 0.0));  // clamped to v_max = 0.5
  const cf::WorldSnapshot& s = w.Snapshot();
  EXPECT_EQ(s.tick, 1);
  EXPECT_NEAR(s.bodies[0].p_m.x(), -1.0 + 0.2 * 0.5, 1e-15);
  EXPECT_NEAR(s.bodies[0].v_mps.x(), 0.5, 1e-15);
  EXPECT_NEAR(s.robots[0].reward, -0.01, 1e-15);
}

TEST(WorldTest, MissingAndStaleCommandsAreHeldAndCounted) {
  World w(Scenario(), 1);
  w.Step(Drive(w, 0.5, 0.0));
  std::vector<cf::Command> only0{{0, 1, 0.0, 0.0, -1, 0}, {1, 0, 0.0, 0.0, -1, 0}};  // 1 is stale
  const StepReport r = w.Step(only0);
  EXPECT_EQ(r.held_commands, 1);
  EXPECT_EQ(r.held_robot_ids, (std::vector<int>{1}));
  EXPECT_EQ(w.HeldCommandsEpisode(), 1u);
  const cf::WorldSnapshot& s = w.Snapshot();
  EXPECT_NEAR(s.bodies[0].p_m.x(), -0.9, 1e-12);  // stopped
  // Safe hold: robot 1 brakes to 0.25 m/s on its heading.
  EXPECT_NEAR(s.bodies[1].p_m.x(), -1.0 + 0.1 + 0.2 * 0.5 * kSafeHoldSpeedFactor, 1e-12);
  EXPECT_FALSE(s.robots[0].held);
  EXPECT_TRUE(s.robots[1].held);
  EXPECT_EQ(w.Step({}).held_commands, 2);
  EXPECT_EQ(w.HeldCommandsTotal(), 3u);
  w.ResetEpisode(1);
  EXPECT_EQ(w.HeldCommandsEpisode(), 0u);
}

TEST(WorldTest, SafeHoldKeepsTheHeadingAndBrakesInsteadOfCircling) {
  World w(Scenario(), 1);
  const double heading = w.Snapshot().bodies[1].heading_rad;
  std::vector<cf::Command> turn{{0, 0, 0.5, 0.3, -1, 0}, {1, 0, 0.5, 0.3, -1, 0}};
  w.Step(turn);  // both turn by 0.3 rad at full speed
  const double turned = w.Snapshot().bodies[1].heading_rad;
  EXPECT_NEAR(turned, heading + 0.3, 1e-12);
  double speed = 0.5;
  for (int k = 1; k < 8; ++k) {
    std::vector<cf::Command> only0{{0, k, 0.5, 0.0, -1, 0}};
    w.Step(only0);  // robot 1's agent is gone
    speed *= kSafeHoldSpeedFactor;
    EXPECT_NEAR(w.Snapshot().bodies[1].heading_rad, turned, 1e-12) << "step " << k;
    EXPECT_NEAR(w.Snapshot().bodies[1].v_mps.norm(), speed, 1e-12) << "step " << k;
    EXPECT_TRUE(w.Snapshot().robots[1].held);
  }
  EXPECT_LT(w.Snapshot().bodies[1].v_mps.norm(), 0.01);  // at rest within 7 steps
}

TEST(WorldTest, RejectsUnknownAndDuplicateCommands) {
  World w(Scenario(), 1);
  std::vector<cf::Command> unknown{{7, 0, 0.0, 0.0, -1, 0}};
  EXPECT_THROW(w.Step(unknown), std::invalid_argument);
  std::vector<cf::Command> dup{{0, 0, 0.0, 0.0, -1, 0}, {0, 0, 0.0, 0.0, -1, 0}};
  EXPECT_THROW(w.Step(dup), std::invalid_argument);
}

TEST(WorldTest, TimeoutAfterMaxSteps) {
  World w(Scenario(), 1);
  int steps = 0;
  while (!w.EpisodeDone()) {
    w.Step(Drive(w, 0.0, 0.0));
    ++steps;
  }
  EXPECT_EQ(steps, 20);
  EXPECT_EQ(w.Snapshot().end, cf::EpisodeEnd::kTimeout);
  EXPECT_TRUE(w.Snapshot().robots[0].done);
  EXPECT_THROW(w.Step(Drive(w, 0.0, 0.0)), std::logic_error);
}

TEST(WorldTest, SuccessWhenAllRobotsAtGoal) {
  core::config::ScenarioConfig s = Scenario();
  s.max_steps = 100;
  World w(s, 1);
  // Straight east at 0.5 m/s: 2 m in 20 steps of 0.1 m.
  while (!w.EpisodeDone()) w.Step(Drive(w, 0.5, 0.0));
  EXPECT_EQ(w.Snapshot().end, cf::EpisodeEnd::kSuccess);
  EXPECT_EQ(w.Snapshot().tick, 20);
  EXPECT_NEAR(w.Snapshot().robots[0].reward, 1.0, 1e-15);
}

TEST(WorldTest, CollisionEndsTheEpisodeWithTheEq16Penalty) {
  World w(Scenario(), 1);
  // Robot 0 (y = -0.3) turns towards robot 1 (y = +0.3) and drives into it.
  std::vector<cf::Command> c{{0, 0, 0.5, std::numbers::pi / 2.0 * 0.4, -1, 0},
                             {1, 0, 0.0, 0.0, -1, 0}};
  int guard = 0;
  while (!w.EpisodeDone() && guard++ < 20) {
    c[0].tick = c[1].tick = w.Snapshot().tick;
    w.Step(c);
    c[0].heading_change_rad = 0.0;
    if (w.Snapshot().bodies[0].heading_rad < std::numbers::pi / 2.0 - 1e-9) {
      c[0].heading_change_rad = std::numbers::pi / 2.0 - w.Snapshot().bodies[0].heading_rad;
    }
  }
  ASSERT_EQ(w.Snapshot().end, cf::EpisodeEnd::kCollision);
  EXPECT_TRUE(w.Snapshot().robots[0].collided);
  EXPECT_TRUE(w.Snapshot().robots[1].collided);
  EXPECT_EQ(w.Snapshot().robots[0].reward, -0.25);
  EXPECT_LT((w.Snapshot().bodies[0].p_m - w.Snapshot().bodies[1].p_m).norm(), 0.2);
}

TEST(WorldTest, ObstaclesFollowTheirPlan) {
  core::config::ScenarioConfig s = Scenario();
  s.obstacles.pattern = core::config::ObstaclePattern::kSide;
  s.obstacles.count = 2;
  World w(s, 3);
  const cf::EpisodeScenario plan = cf::GenerateEpisode(s, 3, 0);
  for (int k = 0; k < 5 && !w.EpisodeDone(); ++k) w.Step(Drive(w, 0.0, 0.0));
  Eigen::Vector2d p;
  Eigen::Vector2d v;
  cf::ObstacleAt(plan.obstacles[1], w.Snapshot().tick * s.dt_s, &p, &v);
  EXPECT_EQ(w.Snapshot().bodies[3].p_m, p);
  EXPECT_EQ(w.Snapshot().bodies[3].kind, cf::BodyKind::kObstacle);
}

}  // namespace
}  // namespace swarm::world_sim
