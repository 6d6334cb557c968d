// Commands cross the wire field for field, including the counters the world sums.
#include "idl/formation_convert.hpp"

#include <gtest/gtest.h>

namespace swarm::wire {
namespace {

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
  const core::formation::Command back = FromWire(m);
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

}  // namespace
}  // namespace swarm::wire
