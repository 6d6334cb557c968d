// A run on several hosts (hosts:): which host each process of the launch plan runs on, and the
// command line each launcher makes of it.
#include "orchestrator/host_launch.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "orchestrator/launch_plan.hpp"

namespace swarm::orchestrator {
namespace {

using core::config::HostConfig;
using core::config::HostLauncher;

// 4 robots, 2 per process, a learned policy; world and learner on h1 (local), robots 0-1 on h2
// (netns), 2-3 on h3 (ssh).
core::config::RunConfig ThreeHosts() {
  core::config::RunConfig c;
  core::config::FormationConfig f;
  for (int i = 0; i < 4; ++i) f.robots.push_back({{0.5 * i, 0.0}, 0.1});
  c.scenario.formations.push_back(f);
  c.deployment.robots_per_process = 2;
  c.run.policy = core::config::PolicyKind::kBnlIds;
  c.hosts.world = "h1";
  c.hosts.machines = {{"h1", "10.231.0.1", HostLauncher::kLocal, "", {}},
                      {"h2", "10.231.0.2", HostLauncher::kNetns, "ns2", {0, 1}},
                      {"h3", "10.231.0.3", HostLauncher::kSsh, "me@m3", {2, 3}}};
  return c;
}

LaunchParams Params() {
  LaunchParams p;
  p.bin_dir = "/opt/bnl/bin";
  p.out_dir = "/shared/run";
  p.config_yaml = "/shared/run/config.yaml";
  for (const char* role : {"world", "agents_0-1", "agents_2-3", "learner"}) {
    p.cyclone_xml[role] = std::string("<x role='") + role + "'/>";
  }
  return p;
}

TEST(HostLaunch, EveryProcessRunsOnTheHostItIsPlacedOn) {
  const core::config::RunConfig c = ThreeHosts();
  EXPECT_EQ(ProcessHost(c, "world"), 0);
  EXPECT_EQ(ProcessHost(c, "learner"), 0);  // hosts.learner empty: the world's
  EXPECT_EQ(ProcessHost(c, "orchestrator"), 0);
  EXPECT_EQ(ProcessHost(c, "agents_0-1"), 1);
  EXPECT_EQ(ProcessHost(c, "agents_2-3"), 2);
  core::config::RunConfig moved = c;
  moved.hosts.learner = "h3";
  EXPECT_EQ(ProcessHost(moved, "learner"), 2);
  EXPECT_EQ(ProcessHost(core::config::RunConfig{}, "world"), -1);  // no hosts
}

TEST(HostLaunch, NetnsAndSshWrapTheCommandAndLocalLeavesIt) {
  if (FindProgram("ip").empty() || FindProgram("ssh").empty()) {
    GTEST_SKIP() << "needs ip and ssh installed (only their paths are used)";
  }
  const std::vector<ProcessSpec> plan = MakeLaunchPlan(ThreeHosts(), Params());
  ASSERT_EQ(plan.size(), 4u);
  // The world on the local host: as without hosts.
  EXPECT_EQ(plan[0].argv[0], "/opt/bnl/bin/swarm-world");
  EXPECT_EQ(plan[0].extra_env, std::vector<std::string>{"CYCLONEDDS_URI=<x role='world'/>"});
  // netns: ip netns exec NS, then the unchanged command; the environment passes through ip.
  const ProcessSpec& netns = plan[1];
  EXPECT_EQ(netns.argv[0], FindProgram("ip").string());
  EXPECT_EQ(std::vector<std::string>(netns.argv.begin() + 1, netns.argv.begin() + 5),
            (std::vector<std::string>{"netns", "exec", "ns2", "/opt/bnl/bin/swarm-agent"}));
  EXPECT_EQ(netns.extra_env,
            std::vector<std::string>{"CYCLONEDDS_URI=<x role='agents_0-1'/>"});
  EXPECT_EQ(netns.restart_args, std::vector<std::string>{"--rejoin"});
  // ssh: one remote command, the environment in it, every word quoted.
  const ProcessSpec& ssh = plan[2];
  ASSERT_EQ(ssh.argv.size(), 8u);
  EXPECT_EQ(ssh.argv[0], FindProgram("ssh").string());
  EXPECT_EQ(std::vector<std::string>(ssh.argv.begin() + 1, ssh.argv.begin() + 7),
            (std::vector<std::string>{"-tt", "-o", "BatchMode=yes", "-o", "ConnectTimeout=10",
                                      "me@m3"}));
  EXPECT_EQ(ssh.argv[7].rfind("env 'CYCLONEDDS_URI=<x role='\\''agents_2-3'\\''/>' "
                              "'/opt/bnl/bin/swarm-agent' '--config' '/shared/run/config.yaml'",
                              0),
            0u)
      << ssh.argv[7];
  EXPECT_NE(ssh.argv[7].find("'--robot-id' '2' '--robots' '2'"), std::string::npos);
  EXPECT_TRUE(ssh.extra_env.empty());
  EXPECT_EQ(ssh.log_file, "/shared/run/logs/agents_2-3.log");
  // The learner with the world.
  EXPECT_EQ(plan[3].argv[0], "/opt/bnl/bin/swarm-learner");
}

TEST(HostLaunch, ShellQuoteKeepsEveryCharacter) {
  EXPECT_EQ(ShellQuote("plain"), "'plain'");
  EXPECT_EQ(ShellQuote(""), "''");
  EXPECT_EQ(ShellQuote("it's $HOME `x` \"y\""), "'it'\\''s $HOME `x` \"y\"'");
}

}  // namespace
}  // namespace swarm::orchestrator
