// The shard rule (core/formation/world_shard.hpp): a process's robots and their in-neighbours,
// ascending, each once; robots outside the layout are refused.
#include "core/formation/world_shard.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace swarm::core::formation {
namespace {

// Two formations of 3 (robots 0-2 and 3-5) and 2 obstacles.
ScenarioLayout TwoFormations(control::Topology topology) {
  config::ScenarioConfig s;
  for (int f = 0; f < 2; ++f) {
    config::FormationConfig fc;
    fc.start_m = {-2.0, 2.0 * f};
    fc.goal_m = {2.0, 2.0 * f};
    fc.topology = topology;
    for (int i = 0; i < 3; ++i) fc.robots.push_back({{0.0, 0.3 * i}, 0.1});
    s.formations.push_back(fc);
  }
  s.obstacles.count = 2;
  s.obstacles.pattern = config::ObstaclePattern::kOpposite;
  return BuildLayout(s);
}

TEST(WorldShard, HoldsTheProcessRobotsAndTheirInNeighbours) {
  const ScenarioLayout complete = TwoFormations(control::Topology::kComplete);
  EXPECT_EQ(FormationShard(complete, 0, 1), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(FormationShard(complete, 2, 2), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(FormationShard(complete, 0, 6), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  // Chain 0 -> 1 -> 2: robot 3 (the head of the second chain) reads nobody.
  const ScenarioLayout chain = TwoFormations(control::Topology::kChain);
  EXPECT_EQ(FormationShard(chain, 3, 1), (std::vector<int>{3}));
  EXPECT_EQ(FormationShard(chain, 4, 2), (std::vector<int>{3, 4, 5}));
  EXPECT_THROW(FormationShard(chain, 5, 2), std::invalid_argument);
  EXPECT_THROW(FormationShard(chain, -1, 1), std::invalid_argument);
  EXPECT_THROW(FormationShard(chain, 0, 0), std::invalid_argument);
}

TEST(WorldShard, PlaceholdersKeepIdAndKindAndAreNaN) {
  const ScenarioLayout layout = TwoFormations(control::Topology::kComplete);
  const BodyState robot = BodyOutsideShard(layout, 5);
  const BodyState obstacle = BodyOutsideShard(layout, 6);
  EXPECT_EQ(robot.id, 5);
  EXPECT_EQ(robot.kind, BodyKind::kRobot);
  EXPECT_EQ(obstacle.kind, BodyKind::kObstacle);
  for (const BodyState& b : {robot, obstacle}) {
    EXPECT_TRUE(std::isnan(b.p_m.x()) && std::isnan(b.p_m.y()) && std::isnan(b.v_mps.x()) &&
                std::isnan(b.v_mps.y()) && std::isnan(b.heading_rad) && std::isnan(b.radius_m));
  }
  const RobotStatus r = RobotOutsideShard(4);
  EXPECT_EQ(r.id, 4);
  EXPECT_TRUE(std::isnan(r.reward));
  EXPECT_FALSE(r.done || r.collided || r.at_goal || r.held);
}

}  // namespace
}  // namespace swarm::core::formation
