// Commands cross the wire field for field, including the counters the world sums, and world
// and neighbour states that do not fit the run are refused with their reason; a world_state
// shard must carry exactly its bodies.
#include "idl/formation_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace swarm::wire {
namespace {

using runfiles::DropReason;

RunShape FourRobots() {
  RunShape s;
  s.robots = 4;
  s.bodies = 5;
  s.episodes = 10;
  return s;
}

// A batch of two robots' commands (robots 2 and 3 of a process starting at robot 2).
CommandBatchMessage TwoCommands() {
  CommandBatchMessage batch;
  batch.Begin(2, 1, 0, 6);
  core::formation::Command c;
  c.robot_id = 2;
  batch.Add(c);
  c.robot_id = 3;
  batch.Add(c);
  return batch;
}

TEST(FormationConvertTest, CommandBatchRoundTripKeepsEveryField) {
  core::formation::Command c;
  c.robot_id = 3;
  c.tick = 41;
  c.speed_mps = 0.1 + 0.2;
  c.heading_change_rad = -0.0625;
  c.action_index = 7;
  c.policy_version = 12;
  c.missing_neighbours = 2;
  c.zeta = 0.1 + 0.7;
  c.explored = 1;
  c.rho2 = 0.25;
  c.noise_variance = 1.0 / 3.0;
  c.ratio = 17.5;
  c.epistemic_gate = 1;
  core::formation::Command other;
  other.robot_id = 2;
  other.tick = 41;
  other.speed_mps = 0.5;
  CommandBatchMessage batch;
  batch.Begin(2, 99, 5, 41);
  batch.Add(other);
  batch.Add(c);
  const swarm_wire_CommandBatch& m = batch.msg();
  EXPECT_EQ(m.first_robot, 2u);
  EXPECT_EQ(m.run_id, 99u);
  EXPECT_EQ(m.episode, 5);
  EXPECT_EQ(m.tick, 41);
  ASSERT_EQ(m.commands._length, 2u);
  const Checked<CommandBatch> checked = FromWire(m, FourRobots());
  ASSERT_TRUE(checked.ok()) << checked.rejection().detail;
  EXPECT_EQ(checked.value().first_robot, 2);
  EXPECT_EQ(checked.value().episode, 5);
  EXPECT_EQ(checked.value().tick, 41);
  ASSERT_EQ(checked.value().commands.size(), 2u);
  EXPECT_EQ(checked.value().commands[0].robot_id, 2);
  EXPECT_EQ(checked.value().commands[0].speed_mps, 0.5);
  EXPECT_TRUE(std::isnan(checked.value().commands[0].zeta));  // NaN survives: no decision
  const core::formation::Command& back = checked.value().commands[1];
  EXPECT_EQ(back.robot_id, 3);
  EXPECT_EQ(back.tick, 41);  // the batch's tick
  EXPECT_EQ(back.speed_mps, c.speed_mps);  // exact: doubles are not rounded on the way
  EXPECT_EQ(back.heading_change_rad, -0.0625);
  EXPECT_EQ(back.action_index, 7);
  EXPECT_EQ(back.policy_version, 12u);
  EXPECT_EQ(back.missing_neighbours, 2u);
  EXPECT_EQ(back.zeta, c.zeta);
  EXPECT_EQ(back.explored, 1);
  EXPECT_EQ(back.rho2, 0.25);
  EXPECT_EQ(back.noise_variance, c.noise_variance);
  EXPECT_EQ(back.ratio, 17.5);
  EXPECT_EQ(back.epistemic_gate, 1);
  EXPECT_EQ(checked.value().drops, runfiles::DropCounts{});
}

TEST(FormationConvertTest, BeginStartsAnEmptyBatch) {
  CommandBatchMessage batch = TwoCommands();
  batch.SetDrops([] {
    runfiles::DropCounts d;
    d[DropReason::kRange] = 1;
    return d;
  }());
  batch.Begin(0, 7, -1, -1);  // a readiness announcement: well formed
  EXPECT_EQ(batch.msg().commands._length, 0u);
  EXPECT_EQ(batch.msg().dropped_samples, 0u);
  const Checked<CommandBatch> checked = FromWire(batch.msg(), FourRobots());
  ASSERT_TRUE(checked.ok());
  EXPECT_EQ(checked.value().tick, -1);
  EXPECT_TRUE(checked.value().commands.empty());
}

TEST(FormationConvertTest, CommandBatchCarriesItsDropsByReason) {
  runfiles::DropCounts drops;
  drops[DropReason::kShape] = 2;
  drops[DropReason::kForeign] = 5;
  CommandBatchMessage batch = TwoCommands();
  batch.SetDrops(drops);
  EXPECT_EQ(batch.msg().dropped_samples, 7u);
  const Checked<CommandBatch> checked = FromWire(batch.msg(), FourRobots());
  ASSERT_TRUE(checked.ok());
  EXPECT_EQ(checked.value().drops, drops);
}

TEST(FormationConvertTest, MalformedCommandBatchesAreRefused) {
  CommandBatchMessage batch = TwoCommands();
  // The message's buffer is the batch's own: a copy of the header with a copied buffer lets each
  // case change one field.
  const auto refused = [&](auto&& change) {
    swarm_wire_CommandBatch m = batch.msg();
    std::vector<swarm_wire_RobotCommand> commands(m.commands._buffer,
                                                  m.commands._buffer + m.commands._length);
    m.commands._buffer = commands.data();
    change(m, commands);
    const Checked<CommandBatch> c = FromWire(m, FourRobots());
    return c.ok() ? std::optional<DropReason>() : std::optional(c.rejection().reason);
  };
  using Commands = std::vector<swarm_wire_RobotCommand>;
  EXPECT_EQ(refused([](swarm_wire_CommandBatch&, Commands&) {}), std::nullopt);
  EXPECT_EQ(refused([](swarm_wire_CommandBatch& m, Commands&) { m.first_robot = 4; }),
            DropReason::kRange);
  EXPECT_EQ(refused([](swarm_wire_CommandBatch& m, Commands&) { m.tick = -2; }),
            DropReason::kRange);
  EXPECT_EQ(refused([](swarm_wire_CommandBatch&, Commands& c) { c[1].robot_id = 4; }),
            DropReason::kRange);
  // Each robot at most once, in ascending order.
  EXPECT_EQ(refused([](swarm_wire_CommandBatch&, Commands& c) { c[1].robot_id = 2; }),
            DropReason::kRange);
  EXPECT_EQ(refused([](swarm_wire_CommandBatch&, Commands& c) { c[0].robot_id = 3; c[1].robot_id = 2; }),
            DropReason::kRange);
  EXPECT_EQ(refused([](swarm_wire_CommandBatch&, Commands& c) { c[0].epistemic_gate = 2; }),
            DropReason::kRange);
  EXPECT_EQ(refused([](swarm_wire_CommandBatch&, Commands& c) {
              c[1].speed = std::numeric_limits<double>::quiet_NaN();
            }),
            DropReason::kNonFinite);
  EXPECT_EQ(refused([](swarm_wire_CommandBatch&, Commands& c) {
              c[0].heading_change = std::numeric_limits<double>::infinity();
            }),
            DropReason::kNonFinite);
  // Range is checked before finiteness, whichever command fails it.
  EXPECT_EQ(refused([](swarm_wire_CommandBatch&, Commands& c) {
              c[0].speed = std::numeric_limits<double>::quiet_NaN();
              c[1].robot_id = 9;
            }),
            DropReason::kRange);
}

TEST(FormationConvertTest, AgentStateMustFitTheRun) {
  core::formation::AgentState a;
  a.robot_id = 1;
  a.tick = 3;
  a.p_m = {1000.0, 0.0};  // absurd but well formed: provenance's to refuse
  swarm_wire_AgentState m = ToWire(a, 1, 2);
  const Checked<core::formation::AgentState> far = FromWire(m, FourRobots());
  ASSERT_TRUE(far.ok());
  EXPECT_EQ(far.value().p_m.x(), 1000.0);
  m.px = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(FromWire(m, FourRobots()).rejection().reason, DropReason::kNonFinite);
  m = ToWire(a, 1, 2);
  m.robot_id = 1000;
  EXPECT_EQ(FromWire(m, FourRobots()).rejection().reason, DropReason::kRange);
  m = ToWire(a, 1, std::numeric_limits<int>::max());
  EXPECT_EQ(FromWire(m, FourRobots()).rejection().reason, DropReason::kRange);
}

TEST(FormationConvertTest, WorldStateMustFitTheRun) {
  core::formation::WorldSnapshot s;
  s.episode = 2;
  s.tick = 7;
  for (int i = 0; i < 5; ++i) {
    core::formation::BodyState b;
    b.id = i;
    b.radius_m = 0.2;
    s.bodies.push_back(b);
  }
  for (int i = 0; i < 4; ++i) {
    core::formation::RobotStatus r;
    r.id = i;
    s.robots.push_back(r);
  }
  WorldStateMessage message;
  message.Fill(s, swarm_wire_kPhaseTick);
  ASSERT_TRUE(FromWire(message.msg(), FourRobots()).ok());
  swarm_wire_WorldState bad = message.msg();
  bad.bodies._length = 1;
  EXPECT_EQ(FromWire(bad, FourRobots()).rejection().reason, DropReason::kShape);
  bad = message.msg();
  bad.episode = 10;
  EXPECT_EQ(FromWire(bad, FourRobots()).rejection().reason, DropReason::kRange);
  bad.phase = swarm_wire_kPhaseRunEnd;  // the run's end may name any episode it reached
  EXPECT_TRUE(FromWire(bad, FourRobots()).ok());
  bad = message.msg();
  std::vector<swarm_wire_BodyState> bodies(bad.bodies._buffer, bad.bodies._buffer + 5);
  bodies[3].vx = std::numeric_limits<double>::infinity();
  bad.bodies._buffer = bodies.data();
  EXPECT_EQ(FromWire(bad, FourRobots()).rejection().reason, DropReason::kNonFinite);
}

// Robots 0-3 (in formations 0-1 and 2-3, each a complete pair) and one obstacle (body 4).
core::formation::ScenarioLayout TwoPairsAndAnObstacle() {
  core::formation::ScenarioLayout layout;
  layout.robot_count = 4;
  layout.obstacle_count = 1;
  for (int i = 0; i < 4; ++i) {
    core::formation::RobotLayout r;
    r.id = i;
    r.in_neighbours.push_back({i ^ 1, 1.0, Eigen::Vector2d::Zero()});
    layout.robots.push_back(r);
  }
  return layout;
}

TEST(FormationConvertTest, WorldStateShardCarriesExactlyItsBodies) {
  const core::formation::ScenarioLayout layout = TwoPairsAndAnObstacle();
  core::formation::WorldSnapshot s;
  s.episode = 2;
  s.tick = 7;
  for (int i = 0; i < 5; ++i) {
    core::formation::BodyState b;
    b.id = i;
    b.kind = i < 4 ? core::formation::BodyKind::kRobot : core::formation::BodyKind::kObstacle;
    b.p_m = {0.5 * i, -0.25 * i};
    b.radius_m = 0.2;
    s.bodies.push_back(b);
  }
  for (int i = 0; i < 4; ++i) s.robots.push_back({i, 0.1 * i, false, false, false, false});
  const std::vector<int> shard = {2, 3};  // robots 2-3: the second pair, no obstacle
  WorldStateMessage message;
  message.FillShard(s, swarm_wire_kPhaseTick, shard);
  message.MarkHeld(3);
  message.MarkHeld(0);  // not carried: ignored
  ASSERT_EQ(message.msg().bodies._length, 2u);
  ASSERT_EQ(message.msg().robots._length, 2u);
  Checked<core::formation::WorldSnapshot> got =
      FromWireShard(message.msg(), FourRobots(), layout, shard);
  ASSERT_TRUE(got.ok()) << got.rejection().detail;
  const core::formation::WorldSnapshot& v = got.value();
  ASSERT_EQ(v.bodies.size(), 5u);
  ASSERT_EQ(v.robots.size(), 4u);
  EXPECT_EQ(v.tick, 7);
  EXPECT_EQ(v.bodies[2].p_m, s.bodies[2].p_m);
  EXPECT_EQ(v.bodies[3].p_m, s.bodies[3].p_m);
  EXPECT_TRUE(v.robots[3].held);
  EXPECT_FALSE(v.robots[2].held);
  EXPECT_EQ(v.robots[2].reward, s.robots[2].reward);
  // Outside the shard: right ids and kinds, NaN numbers, no flags.
  for (int i : {0, 1, 4}) {
    EXPECT_EQ(v.bodies[static_cast<std::size_t>(i)].id, i);
    EXPECT_TRUE(std::isnan(v.bodies[static_cast<std::size_t>(i)].p_m.x()));
  }
  EXPECT_EQ(v.bodies[4].kind, core::formation::BodyKind::kObstacle);
  EXPECT_TRUE(std::isnan(v.robots[0].reward));
  EXPECT_FALSE(v.robots[0].held);

  // Another process's shard, the whole snapshot, or a body swapped: refused.
  EXPECT_EQ(FromWireShard(message.msg(), FourRobots(), layout, std::vector<int>{0, 1})
                .rejection()
                .reason,
            DropReason::kRange);
  EXPECT_EQ(FromWireShard(message.msg(), FourRobots(), layout, std::vector<int>{1, 2, 3})
                .rejection()
                .reason,
            DropReason::kShape);
  WorldStateMessage whole;
  whole.Fill(s, swarm_wire_kPhaseTick);
  EXPECT_EQ(FromWireShard(whole.msg(), FourRobots(), layout, shard).rejection().reason,
            DropReason::kShape);
  EXPECT_EQ(FromWire(message.msg(), FourRobots()).rejection().reason, DropReason::kShape);
  swarm_wire_WorldState bad = message.msg();
  std::vector<swarm_wire_BodyState> bodies(bad.bodies._buffer, bad.bodies._buffer + 2);
  bodies[1].px = std::numeric_limits<double>::quiet_NaN();
  bad.bodies._buffer = bodies.data();
  EXPECT_EQ(FromWireShard(bad, FourRobots(), layout, shard).rejection().reason,
            DropReason::kNonFinite);
}

}  // namespace
}  // namespace swarm::wire
