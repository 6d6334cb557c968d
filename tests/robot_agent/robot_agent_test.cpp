#include "robot_agent/robot_agent.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/control/consensus.hpp"
#include "core/control/unicycle.hpp"
#include "core/formation/scenario.hpp"

namespace swarm::robot_agent {
namespace {

namespace cf = core::formation;
namespace cc = core::control;

core::config::ScenarioConfig Scenario(core::control::Topology topology) {
  core::config::ScenarioConfig s;
  core::config::FormationConfig f;
  f.start_m = {-1.0, 0.0};
  f.goal_m = {1.0, 0.0};
  f.topology = topology;
  for (double y : {0.0, 0.4, -0.4}) f.robots.push_back({{0.0, y}, 0.1});
  s.formations.push_back(f);
  return s;
}

cf::WorldSnapshot Snapshot(const core::config::ScenarioConfig& s) {
  const cf::EpisodeScenario ep = cf::GenerateEpisode(s, 1, 0);
  cf::WorldSnapshot snap;
  snap.tick = 4;
  for (std::size_t i = 0; i < ep.robots.size(); ++i) {
    snap.bodies.push_back({static_cast<int>(i), cf::BodyKind::kRobot, ep.robots[i].p_m,
                           Eigen::Vector2d::Zero(), ep.robots[i].heading_rad, 0.1});
    snap.robots.push_back({static_cast<int>(i), 0.0, false, false, false});
  }
  // Put the robots off their formation shape and give them velocities.
  snap.bodies[1].p_m += Eigen::Vector2d(0.2, 0.1);
  snap.bodies[1].v_mps = {0.1, 0.05};
  snap.bodies[2].v_mps = {-0.1, 0.2};
  snap.bodies[0].heading_rad = 0.3;
  return snap;
}

TEST(RobotAgentTest, InNeighboursFollowTheGraph) {
  const auto s = Scenario(core::control::Topology::kLeaderFollower);
  EXPECT_TRUE(RobotAgent(s, 0, ConsensusPolicy{}, 1).InNeighbours().empty());
  EXPECT_EQ(RobotAgent(s, 2, ConsensusPolicy{}, 1).InNeighbours(), (std::vector<int>{0}));
  const auto c = Scenario(core::control::Topology::kComplete);
  EXPECT_EQ(RobotAgent(c, 1, ConsensusPolicy{}, 1).InNeighbours(), (std::vector<int>{0, 2}));
  EXPECT_THROW(RobotAgent(c, 3, ConsensusPolicy{}, 1), std::invalid_argument);
}

TEST(RobotAgentTest, ConsensusCommandIsEq13ThenEq14) {
  const auto s = Scenario(core::control::Topology::kComplete);
  const cf::WorldSnapshot snap = Snapshot(s);
  RobotAgent agent(s, 0, ConsensusPolicy{}, 1);
  const cf::AgentState states[] = {AgentStateFromSnapshot(snap, 2),
                                   AgentStateFromSnapshot(snap, 1)};  // any order
  const cf::Command c = agent.Act(snap, states);
  const cf::ScenarioLayout layout = cf::BuildLayout(s);
  std::vector<cc::NeighbourTerm> terms;
  for (const cf::InNeighbour& n : layout.robots[0].in_neighbours) {
    terms.push_back({snap.bodies[n.robot_id].p_m, snap.bodies[n.robot_id].v_mps, n.d_m, n.a});
  }
  const Eigen::Vector2d v =
      cc::FormationVelocity(s.consensus, snap.bodies[0].p_m, layout.robots[0].goal_m, terms);
  const cc::UnicycleCommand u = cc::CartesianToUnicycle(s.unicycle, 0.3, v);
  EXPECT_EQ(c.robot_id, 0);
  EXPECT_EQ(c.tick, snap.tick);
  EXPECT_DOUBLE_EQ(c.speed_mps, u.v_mps);
  EXPECT_DOUBLE_EQ(c.heading_change_rad, u.dpsi_rad);
  EXPECT_EQ(c.action_index, -1);
  EXPECT_EQ(agent.MissingNeighbours(), 0u);
  EXPECT_EQ(c.missing_neighbours, 0u);
}

TEST(RobotAgentTest, MissingStaleAndForeignStatesAreLeftOut) {
  const auto s = Scenario(core::control::Topology::kLeaderFollower);
  const cf::WorldSnapshot snap = Snapshot(s);
  RobotAgent agent(s, 1, ConsensusPolicy{}, 1);
  cf::AgentState stale = AgentStateFromSnapshot(snap, 0);
  stale.tick = snap.tick + 1;
  const cf::AgentState foreign = AgentStateFromSnapshot(snap, 2);  // not a neighbour of 1
  const cf::AgentState inputs[] = {stale, foreign};
  const cf::Command c = agent.Act(snap, inputs);
  EXPECT_EQ(agent.MissingNeighbours(), 1u);
  EXPECT_EQ(c.missing_neighbours, 1u);  // the command says so, for the world's count
  // Without neighbours only the goal term is left.
  const cf::ScenarioLayout layout = cf::BuildLayout(s);
  const Eigen::Vector2d v =
      cc::FormationVelocity(s.consensus, snap.bodies[1].p_m, layout.robots[1].goal_m, {});
  const cc::UnicycleCommand u = cc::CartesianToUnicycle(s.unicycle, snap.bodies[1].heading_rad, v);
  EXPECT_DOUBLE_EQ(c.speed_mps, u.v_mps);
  EXPECT_DOUBLE_EQ(c.heading_change_rad, u.dpsi_rad);
}

// The agents of one process share one layout: each commands bit for bit what an agent with a
// layout of its own does.
TEST(RobotAgentTest, ASharedLayoutCommandsAsAnOwnOne) {
  const auto s = Scenario(core::control::Topology::kComplete);
  const cf::WorldSnapshot snap = Snapshot(s);
  const auto shared = std::make_shared<const cf::ScenarioLayout>(cf::BuildLayout(s));
  for (int id = 0; id < 3; ++id) {
    RobotAgent own(s, id, ConsensusPolicy{}, 1);
    RobotAgent with_shared(s, shared, id, ConsensusPolicy{}, 1);
    std::vector<cf::AgentState> states;
    for (int j : own.InNeighbours()) states.push_back(AgentStateFromSnapshot(snap, j));
    EXPECT_EQ(with_shared.InNeighbours(), own.InNeighbours());
    const cf::Command a = own.Act(snap, states);
    const cf::Command b = with_shared.Act(snap, states);
    EXPECT_EQ(a.speed_mps, b.speed_mps) << id;  // exact
    EXPECT_EQ(a.heading_change_rad, b.heading_change_rad) << id;
  }
  EXPECT_THROW(RobotAgent(s, nullptr, 0, ConsensusPolicy{}, 1), std::invalid_argument);
}

TEST(ScriptedPolicyTest, TurnsAwayFromAHeadOnObstacleOnly) {
  core::config::ScenarioConfig s;
  core::config::FormationConfig f;
  f.goal_m = {3.0, 0.0};
  f.robots.push_back({{0.0, 0.0}, 0.1});
  s.formations.push_back(f);
  s.obstacles.pattern = core::config::ObstaclePattern::kOpposite;
  s.obstacles.count = 1;
  cf::WorldSnapshot snap;
  snap.bodies.push_back({0, cf::BodyKind::kRobot, {0.0, 0.0}, {0.5, 0.0}, 0.0, 0.1});
  snap.bodies.push_back({1, cf::BodyKind::kObstacle, {1.0, 0.02}, {-0.4, 0.0}, 3.14159, 0.1});
  snap.robots.push_back({0, 0.0, false, false, false});
  core::config::RunConfig rc;
  rc.scenario = s;
  RobotAgent consensus(s, 0, MakePolicy(core::config::PolicyKind::kConsensus, rc), 1);
  RobotAgent scripted(s, 0, MakePolicy(core::config::PolicyKind::kScripted, rc), 1);
  const cf::Command straight = consensus.Act(snap, {});
  EXPECT_NEAR(straight.heading_change_rad, 0.0, 1e-12);
  const cf::Command dodge = scripted.Act(snap, {});
  // The obstacle passes slightly left of the centre line: the robot turns right (clockwise).
  EXPECT_LT(dodge.heading_change_rad, -0.1);
  // Obstacle moved out of the way: the scripted policy adds nothing.
  snap.bodies[1].p_m = {1.0, 2.0};
  const cf::Command free = scripted.Act(snap, {});
  EXPECT_DOUBLE_EQ(free.heading_change_rad, consensus.Act(snap, {}).heading_change_rad);
  EXPECT_DOUBLE_EQ(free.speed_mps, consensus.Act(snap, {}).speed_mps);
}

}  // namespace
}  // namespace swarm::robot_agent
