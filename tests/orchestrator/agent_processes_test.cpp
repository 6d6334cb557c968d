// deployment.robots_per_process in the launch plan and the DDS Security grants: K robots per
// swarm-agent process, the last process the rest, one identity per process allowed its robots'
// partitions only.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "idl/topic_names.hpp"
#include "orchestrator/launch_plan.hpp"
#include "orchestrator/run_security.hpp"

namespace swarm::orchestrator {
namespace {

core::config::RunConfig Robots(
    int robots, int per_process,
    core::config::PolicyKind policy = core::config::PolicyKind::kConsensus) {
  core::config::RunConfig c;
  core::config::FormationConfig f;
  for (int i = 0; i < robots; ++i) f.robots.push_back({{0.5 * i, 0.0}, 0.1});
  c.scenario.formations.push_back(f);
  c.deployment.robots_per_process = per_process;
  c.run.policy = policy;
  return c;
}

LaunchParams Params(const core::config::RunConfig& c) {
  LaunchParams p;
  p.bin_dir = "/bin";
  p.out_dir = "/tmp/run";
  p.config_yaml = "/tmp/run/config.yaml";
  for (const AgentProcess& a : AgentProcesses(c)) p.cyclone_xml[a.name] = "<xml/>";
  for (const char* role : {"world", "learner"}) p.cyclone_xml[role] = "<xml/>";
  return p;
}

// The value after `flag` in argv, or "" when the flag is absent.
std::string Arg(const ProcessSpec& s, const std::string& flag) {
  const auto it = std::find(s.argv.begin(), s.argv.end(), flag);
  return it == s.argv.end() || it + 1 == s.argv.end() ? "" : *(it + 1);
}

TEST(AgentProcesses, OnePerRobotByDefaultNamedAsBefore) {
  const core::config::RunConfig c = Robots(3, 1);
  const std::vector<ProcessSpec> plan = MakeLaunchPlan(c, Params(c));
  ASSERT_EQ(plan.size(), 4u);
  for (int id = 0; id < 3; ++id) {
    const ProcessSpec& s = plan[static_cast<std::size_t>(AgentIndex(c, id))];
    EXPECT_EQ(s.name, "agent_" + std::to_string(id));
    EXPECT_EQ(Arg(s, "--robot-id"), std::to_string(id));
    EXPECT_EQ(Arg(s, "--robots"), "");  // the command line of one robot per process
    EXPECT_EQ(s.restart_args, std::vector<std::string>{"--rejoin"});
  }
  EXPECT_EQ(LaunchedParticipants(c), 3 + 2);
}

TEST(AgentProcesses, KRobotsPerProcessTheLastTakesTheRest) {
  const core::config::RunConfig c = Robots(10, 4, core::config::PolicyKind::kBnlIds);
  const std::vector<AgentProcess> hosts = AgentProcesses(c);
  ASSERT_EQ(hosts.size(), 3u);
  EXPECT_EQ(hosts[0].name, "agents_0-3");
  EXPECT_EQ(hosts[1].name, "agents_4-7");
  EXPECT_EQ(hosts[2].name, "agents_8-9");
  EXPECT_EQ(hosts[2].first_robot, 8);
  EXPECT_EQ(hosts[2].robot_count, 2);
  const std::vector<ProcessSpec> plan = MakeLaunchPlan(c, Params(c));
  ASSERT_EQ(plan.size(), 1u + 3u + 1u);  // world, 3 agent processes, learner
  EXPECT_EQ(LearnerIndex(c), 4);
  EXPECT_EQ(plan[4].name, "learner");
  EXPECT_EQ(AgentIndex(c, 0), 1);
  EXPECT_EQ(AgentIndex(c, 7), 2);
  EXPECT_EQ(AgentIndex(c, 9), 3);
  const ProcessSpec& last = plan[3];
  EXPECT_EQ(Arg(last, "--robot-id"), "8");
  EXPECT_EQ(Arg(last, "--robots"), "2");
  EXPECT_TRUE(last.restart_on_crash);
  EXPECT_EQ(LaunchedParticipants(c), 3 + 2 + 1);
  // A single leftover robot gets the name of one robot per process.
  EXPECT_EQ(AgentProcesses(Robots(5, 4))[1].name, "agent_4");
  EXPECT_EQ(AgentProcesses(Robots(5, 64)).size(), 1u);
}

const wire::ProcessGrant& Role(const std::vector<wire::ProcessGrant>& grants,
                               const std::string& role) {
  const auto it = std::find_if(grants.begin(), grants.end(),
                               [&](const wire::ProcessGrant& g) { return g.role == role; });
  if (it == grants.end()) throw std::out_of_range(role);
  return *it;
}

// The partitions in which `g` may publish `topic`.
std::vector<std::string> PublishPartitions(const wire::ProcessGrant& g, const std::string& topic) {
  for (const wire::TopicGrant& t : g.publish) {
    if (std::find(t.topics.begin(), t.topics.end(), topic) != t.topics.end()) return t.partitions;
  }
  return {"(not allowed)"};
}

TEST(AgentProcesses, OneGrantPerProcessForItsRobotsPartitionsOnly) {
  const core::config::RunConfig one = Robots(3, 1, core::config::PolicyKind::kBnlIds);
  const std::vector<wire::ProcessGrant> per_robot = RunProcessGrants(one);
  const std::vector<wire::ProcessGrant> reference = wire::RunGrants(3, true);
  ASSERT_EQ(per_robot.size(), reference.size());
  for (std::size_t i = 0; i < reference.size(); ++i) {
    EXPECT_EQ(per_robot[i].role, reference[i].role);
    EXPECT_EQ(per_robot[i].subject, reference[i].subject);
  }

  const std::vector<wire::ProcessGrant> packed =
      RunProcessGrants(Robots(5, 3, core::config::PolicyKind::kBnlIds));
  ASSERT_EQ(packed.size(), 2u + 2u + 1u);  // orchestrator, world, agents_0-2, agents_3-4, learner
  const wire::ProcessGrant& first = Role(packed, "agents_0-2");
  EXPECT_EQ(first.subject, wire::SubjectInPermissions("agents_0-2"));
  const std::vector<std::string> mine = {wire::RobotPartition(0), wire::RobotPartition(1),
                                         wire::RobotPartition(2)};
  EXPECT_EQ(PublishPartitions(first, wire::kCommandTopic), mine);
  EXPECT_EQ(PublishPartitions(first, wire::kAgentStateTopic), mine);
  EXPECT_EQ(PublishPartitions(first, wire::kExperienceTopic), std::vector<std::string>{});
  EXPECT_EQ(PublishPartitions(Role(packed, "agents_3-4"), wire::kCommandTopic),
            (std::vector<std::string>{wire::RobotPartition(3), wire::RobotPartition(4)}));
  EXPECT_THROW(Role(packed, "agent_0"), std::out_of_range);
  EXPECT_NO_THROW(Role(packed, "learner"));
}

}  // namespace
}  // namespace swarm::orchestrator
