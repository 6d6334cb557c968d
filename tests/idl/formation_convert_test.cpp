// Commands cross the wire field for field, including the counters the world sums, and world
// and neighbour states that do not fit the run are refused with their reason.
#include "idl/formation_convert.hpp"

#include <gtest/gtest.h>

#include <limits>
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

TEST(FormationConvertTest, CommandRoundTripKeepsEveryField) {
  core::formation::Command c;
  c.robot_id = 3;
  c.tick = 41;
  c.speed_mps = 0.1 + 0.2;
  c.heading_change_rad = -0.0625;
  c.action_index = 7;
  c.policy_version = 12;
  c.missing_neighbours = 2;
  c.dropped_samples = 4;
  c.zeta = 0.1 + 0.7;
  c.explored = 1;
  c.rho2 = 0.25;
  c.noise_variance = 1.0 / 3.0;
  c.ratio = 17.5;
  const swarm_wire_Command m = ToWire(c, 99, 5);
  EXPECT_EQ(m.run_id, 99u);
  EXPECT_EQ(m.episode, 5);
  const Checked<core::formation::Command> checked = FromWire(m, FourRobots());
  ASSERT_TRUE(checked.ok());
  const core::formation::Command& back = checked.value();
  EXPECT_EQ(back.robot_id, 3);
  EXPECT_EQ(back.tick, 41);
  EXPECT_EQ(back.speed_mps, c.speed_mps);  // exact: doubles are not rounded on the way
  EXPECT_EQ(back.heading_change_rad, -0.0625);
  EXPECT_EQ(back.action_index, 7);
  EXPECT_EQ(back.policy_version, 12u);
  EXPECT_EQ(back.missing_neighbours, 2u);
  EXPECT_EQ(back.dropped_samples, 4u);
  EXPECT_EQ(back.zeta, c.zeta);
  EXPECT_EQ(back.explored, 1);
  EXPECT_EQ(back.rho2, 0.25);
  EXPECT_EQ(back.noise_variance, c.noise_variance);
  EXPECT_EQ(back.ratio, 17.5);
}

TEST(FormationConvertTest, CommandCarriesItsDropsByReason) {
  runfiles::DropCounts drops;
  drops[DropReason::kShape] = 2;
  drops[DropReason::kForeign] = 5;
  swarm_wire_Command m = ToWire(core::formation::Command{}, 1, 0);
  SetDrops(drops, &m);
  EXPECT_EQ(m.dropped_samples, 7u);
  EXPECT_EQ(DropsOf(m), drops);
}

TEST(FormationConvertTest, MalformedCommandsAreRefused) {
  swarm_wire_Command m = ToWire(core::formation::Command{}, 1, 0);
  m.robot_id = 4;
  EXPECT_EQ(FromWire(m, FourRobots()).rejection().reason, DropReason::kRange);
  m.robot_id = 0;
  m.speed = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(FromWire(m, FourRobots()).rejection().reason, DropReason::kNonFinite);
  m.speed = 0.0;
  m.tick = -1;  // the readiness announcement is well formed
  EXPECT_TRUE(FromWire(m, FourRobots()).ok());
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

}  // namespace
}  // namespace swarm::wire
