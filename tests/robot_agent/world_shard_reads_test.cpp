// The world_state shard (core/formation/world_shard.hpp) holds every body and outcome a robot
// of the process reads: over many random scenes, deployments and states, every robot's
// agent_state, Eq. 13-14 command and episode end from its process's shard (through the wire
// conversion both ends use: WorldStateMessage::FillShard, FromWireShard) equal, bit for bit,
// what the whole snapshot gives. Outside the shard everything is NaN, so a read outside it
// gives a different command (Eq. 13 of a NaN position is a NaN velocity, which
// CartesianToUnicycle turns into a stand-still command): the second test shows the check
// catches one, for a robot of another process. The shard is on for consensus only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/formation/layout.hpp"
#include "core/formation/world_shard.hpp"
#include "idl/formation_convert.hpp"
#include "robot_agent/robot_agent.hpp"

namespace swarm::robot_agent {
namespace {

namespace cf = core::formation;
namespace cc = core::control;

// A random scene: 1-6 formations of 2-8 robots with random graphs, 0-20 obstacles.
core::config::ScenarioConfig RandomScenario(core::math::Rng& rng) {
  const cc::Topology topologies[] = {cc::Topology::kComplete, cc::Topology::kRing,
                                     cc::Topology::kChain, cc::Topology::kLeaderFollower};
  core::config::ScenarioConfig s;
  const int formations = std::uniform_int_distribution<int>(1, 6)(rng);
  for (int f = 0; f < formations; ++f) {
    core::config::FormationConfig fc;
    fc.start_m = {-2.0, 1.5 * f};
    fc.goal_m = {2.0, 1.5 * f};
    fc.topology = topologies[std::uniform_int_distribution<int>(0, 3)(rng)];
    const int n = std::uniform_int_distribution<int>(2, 8)(rng);
    for (int i = 0; i < n; ++i) fc.robots.push_back({{0.0, 0.3 * i}, 0.1});
    s.formations.push_back(fc);
  }
  s.obstacles.count = std::uniform_int_distribution<int>(0, 20)(rng);
  s.obstacles.pattern = s.obstacles.count > 0 ? core::config::ObstaclePattern::kOpposite
                                              : core::config::ObstaclePattern::kNone;
  return s;
}

// A random snapshot of the layout's bodies: positions, velocities, headings, outcomes and held
// flags drawn at random.
cf::WorldSnapshot RandomSnapshot(const cf::ScenarioLayout& layout, core::math::Rng& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 5.0);
  std::uniform_real_distribution<double> vel(-0.5, 0.5);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  std::bernoulli_distribution coin(0.2);
  cf::WorldSnapshot s;
  s.run_id = 9;
  s.episode = 1;
  s.tick = std::uniform_int_distribution<int>(1, 400)(rng);
  for (int id = 0; id < layout.BodyCount(); ++id) {
    cf::BodyState b;
    b.id = id;
    b.kind = id < layout.robot_count ? cf::BodyKind::kRobot : cf::BodyKind::kObstacle;
    b.p_m = {pos(rng), pos(rng)};
    b.v_mps = {vel(rng), vel(rng)};
    b.heading_rad = angle(rng);
    b.radius_m = 0.1;
    s.bodies.push_back(b);
  }
  for (int id = 0; id < layout.robot_count; ++id) {
    s.robots.push_back({id, vel(rng), coin(rng), coin(rng), coin(rng), coin(rng)});
  }
  return s;
}

// The snapshot a process of robots first .. first + count - 1 sees: its shard written by the
// world's conversion and read by the agent's.
cf::WorldSnapshot ThroughShard(const cf::WorldSnapshot& whole, const cf::ScenarioLayout& layout,
                               const wire::RunShape& shape, int first, int count) {
  const std::vector<int> shard = cf::FormationShard(layout, first, count);
  wire::WorldStateMessage msg;
  msg.FillShard(whole, swarm_wire_kPhaseTick, shard);
  wire::Checked<cf::WorldSnapshot> s = wire::FromWireShard(msg.msg(), shape, layout, shard);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.rejection().detail);
  return s.ok() ? s.value() : cf::WorldSnapshot{};
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameCommand(const cf::Command& a, const cf::Command& b, int robot) {
  EXPECT_TRUE(std::isfinite(a.speed_mps) && std::isfinite(a.heading_change_rad)) << robot;
  EXPECT_TRUE(SameBits(a.speed_mps, b.speed_mps)) << robot;
  EXPECT_TRUE(SameBits(a.heading_change_rad, b.heading_change_rad)) << robot;
  EXPECT_EQ(a.action_index, b.action_index) << robot;
  EXPECT_EQ(a.missing_neighbours, b.missing_neighbours) << robot;
}

wire::RunShape ShapeOf(const cf::ScenarioLayout& layout) {
  wire::RunShape shape;
  shape.robots = layout.robot_count;
  shape.bodies = layout.BodyCount();
  shape.episodes = 4;
  return shape;
}

TEST(WorldShardReads, EveryRobotReadsOnlyItsShardOverRandomScenes) {
  core::math::Rng rng = core::math::MakeRng(23, {4});
  int robots_checked = 0;
  for (int scene = 0; scene < 200; ++scene) {
    const core::config::ScenarioConfig scenario = RandomScenario(rng);
    const cf::ScenarioLayout layout = cf::BuildLayout(scenario);
    const wire::RunShape shape = ShapeOf(layout);
    const cf::WorldSnapshot whole = RandomSnapshot(layout, rng);
    const core::config::DeploymentConfig deployment{
        std::uniform_int_distribution<int>(1, layout.robot_count)(rng)};
    for (const core::config::RobotRange& range :
         core::config::AgentProcessRanges(layout.robot_count, deployment)) {
      const int first = range.first_robot;
      const int count = range.robot_count;
      const cf::WorldSnapshot mine = ThroughShard(whole, layout, shape, first, count);
      ASSERT_EQ(mine.bodies.size(), whole.bodies.size());
      for (int i = first; i < first + count; ++i) {
        RobotAgent from_whole(scenario, i, ConsensusPolicy{}, 5);
        RobotAgent from_shard(scenario, i, ConsensusPolicy{}, 5);
        // Its agent_state: its own body.
        const cf::AgentState own = AgentStateFromSnapshot(mine, i);
        const cf::AgentState own_whole = AgentStateFromSnapshot(whole, i);
        EXPECT_EQ(own.p_m, own_whole.p_m);
        EXPECT_EQ(own.v_mps, own_whole.v_mps);
        // The in-neighbours' states come from their own processes (their shards hold their own
        // bodies: this same test, for their process); whom to wait for is their held flag.
        std::vector<cf::AgentState> states;
        for (int j : from_whole.InNeighbours()) {
          states.push_back(AgentStateFromSnapshot(whole, j));
          const auto u = static_cast<std::size_t>(j);
          EXPECT_EQ(mine.robots[u].held, whole.robots[u].held) << i << " <- " << j;
          // Read by EndEpisode at the final snapshot (consensus from the bodies themselves).
          EXPECT_EQ(mine.bodies[u].p_m, whole.bodies[u].p_m) << i << " <- " << j;
          EXPECT_EQ(mine.bodies[u].v_mps, whole.bodies[u].v_mps) << i << " <- " << j;
        }
        // Drop one neighbour state now and then: the missing count must agree too.
        if (!states.empty() && scene % 3 == 0) states.pop_back();
        ExpectSameCommand(from_shard.Act(mine, states), from_whole.Act(whole, states), i);
        cf::WorldSnapshot final_mine = mine;
        final_mine.end = cf::EpisodeEnd::kTimeout;
        EXPECT_NO_THROW(from_shard.EndEpisode(final_mine));
        ++robots_checked;
      }
      // Everything outside the shard is a NaN placeholder of the right id and kind.
      const std::vector<int> shard = cf::FormationShard(layout, first, count);
      for (int id = 0; id < layout.BodyCount(); ++id) {
        const auto u = static_cast<std::size_t>(id);
        EXPECT_EQ(mine.bodies[u].id, id);
        EXPECT_EQ(mine.bodies[u].kind, whole.bodies[u].kind);
        const bool in = std::binary_search(shard.begin(), shard.end(), id);
        EXPECT_EQ(std::isnan(mine.bodies[u].p_m.x()), !in) << id;
      }
    }
  }
  // Every scene has at least 2 robots.
  EXPECT_GE(robots_checked, 400);
}

// The check above can fail: a robot of another process reads bodies outside this process's
// shard, and its command from this shard is not the whole snapshot's.
TEST(WorldShardReads, ARobotOutsideTheShardGetsAnotherCommand) {
  core::config::ScenarioConfig scenario;
  for (int f = 0; f < 2; ++f) {
    core::config::FormationConfig fc;
    fc.start_m = {-2.0, 2.0 * f};
    fc.goal_m = {2.0, 2.0 * f};
    for (int i = 0; i < 4; ++i) fc.robots.push_back({{0.0, 0.3 * i}, 0.1});
    scenario.formations.push_back(fc);
  }
  const cf::ScenarioLayout layout = cf::BuildLayout(scenario);
  core::math::Rng rng = core::math::MakeRng(23, {5});
  const cf::WorldSnapshot whole = RandomSnapshot(layout, rng);
  // Process of robots 0-3 (formation 0); robot 4 is of formation 1.
  const cf::WorldSnapshot mine = ThroughShard(whole, layout, ShapeOf(layout), 0, 4);
  EXPECT_EQ(cf::FormationShard(layout, 0, 4), (std::vector<int>{0, 1, 2, 3}));
  RobotAgent outsider(scenario, 4, ConsensusPolicy{}, 5);
  const cf::Command from_shard = outsider.Act(mine, {});
  const cf::Command from_whole = outsider.Act(whole, {});
  // Robot 4 is far from its goal in the random scene: it drives (or turns) there.
  ASSERT_TRUE(from_whole.speed_mps != 0.0 || from_whole.heading_change_rad != 0.0);
  EXPECT_FALSE(SameBits(from_shard.speed_mps, from_whole.speed_mps) &&
               SameBits(from_shard.heading_change_rad, from_whole.heading_change_rad));
}

TEST(WorldShardReads, OnlyConsensusIsSharded) {
  using core::config::PolicyKind;
  EXPECT_TRUE(cf::ReadsFormationShardOnly(PolicyKind::kConsensus));
  // They scan every body (time to collision, ORCA lines, the observation's k nearest, the
  // safety shield): the whole snapshot.
  for (PolicyKind k : {PolicyKind::kScripted, PolicyKind::kOrca, PolicyKind::kBnlIds,
                       PolicyKind::kBnlTs, PolicyKind::kDqn}) {
    EXPECT_FALSE(cf::ReadsFormationShardOnly(k)) << core::config::PolicyKindName(k);
  }
  // Sharded runs: consensus with several robots per process.
  core::config::RunConfig run;
  run.run.policy = PolicyKind::kConsensus;
  run.deployment.robots_per_process = 1;
  EXPECT_FALSE(cf::ShardsWorldState(run));
  run.deployment.robots_per_process = 2;
  EXPECT_TRUE(cf::ShardsWorldState(run));
  run.run.policy = PolicyKind::kBnlIds;
  EXPECT_FALSE(cf::ShardsWorldState(run));
}

}  // namespace
}  // namespace swarm::robot_agent
