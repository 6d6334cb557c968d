// Agent hosts (issue 9): deployment.robots_per_process packs K robot agents into one swarm-agent
// process and DDS participant. The runs are byte for byte the in-process run for every K, with a
// learned policy and with DDS Security too; a host process killed with -9 comes back with all
// its robots; and the field is validated.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "idl/cyclone_config.hpp"
#include "process_runner.hpp"
#include "swarm_command.hpp"
#include "run_equality.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

const std::string kScenarios = std::string(BNL_SOURCE_DIR) + "/configs/scenarios/";

// `scenario` (a file of configs/scenarios) with `extra` YAML appended, written into `dir`.
std::string Config(const std::string& dir, const std::string& scenario, const std::string& extra,
                   const std::string& name) {
  const std::string path = dir + "/" + name + ".yaml";
  std::ofstream(path) << ReadFile(kScenarios + scenario) << "\n" << extra;
  return path;
}

std::string Deployment(int k) {
  return "deployment:\n  robots_per_process: " + std::to_string(k) + "\n";
}

// The honest counters of a DDS run whose results are to equal the in-process run's.
void ExpectCleanDdsRun(const nlohmann::json& m, const std::string& what) {
  EXPECT_EQ(m["dds"]["held_commands"], 0) << what << ": a timed-out command (overloaded?)";
  EXPECT_EQ(m["dds"]["missed_neighbour_states"], 0) << what;
  EXPECT_EQ(m["dds"]["dropped_samples"], 0) << what;
  EXPECT_EQ(m["restarts"], 0) << what;
}

TEST(SwarmHosts, EveryRobotsPerProcessPlaysTheInprocRunByteForByte) {
  const std::string dir = MakeTempDir("hosts-eq");
  const std::vector<std::string> args = {"--episodes", "2", "--seed", "7"};
  const auto run = [&](const std::string& config, const std::string& out,
                       std::vector<std::string> more) {
    std::vector<std::string> a = {"run", config, "--out", dir + "/" + out};
    a.insert(a.end(), args.begin(), args.end());
    a.insert(a.end(), more.begin(), more.end());
    const ProcessResult r = Swarm(a);
    EXPECT_EQ(r.exit_code, 0) << out << ": " << r.output;
    return r.exit_code == 0;
  };
  const std::string plain = kScenarios + "formation_opposite.yaml";
  ASSERT_TRUE(run(plain, "inproc", {"--transport", "inproc"}));
  // 4 robots: one per process, 3 + 1 (K does not divide the robots), all four in one process.
  for (int k : {1, 3, 4}) {
    std::string name = "k";  // (not "k" + ...: GCC 12 warns -Wrestrict on that)
    name += std::to_string(k);
    ASSERT_TRUE(run(Config(dir, "formation_opposite.yaml", Deployment(k), name), name, {}));
    const nlohmann::json m = ReadJson(dir + "/" + name + "/metrics.json");
    const int processes = k == 1 ? 4 : k == 3 ? 2 : 1;
    EXPECT_EQ(m["processes"], 1 + processes) << name;  // world + agent processes
    // One command writer per agent process (an instance per robot), not one per robot.
    EXPECT_EQ(m["dds"]["peak_command_writers"], processes) << name;
    ExpectCleanDdsRun(m, name);
    ExpectSameResults(dir + "/" + name, dir + "/inproc", name + " vs inproc");
  }
  // The world_state shard (core/formation/world_shard.hpp) is on for consensus with several
  // robots per process only: K = 4 read its shard, K = 1 the whole snapshot.
  EXPECT_TRUE(fs::exists(dir + "/k4/logs/identities/world_state_0.guid"));
  EXPECT_FALSE(fs::exists(dir + "/k1/logs/identities/world_state_0.guid"));
  EXPECT_TRUE(fs::exists(dir + "/k3/logs/agents_0-2.log"));
  EXPECT_TRUE(fs::exists(dir + "/k3/logs/agent_3.log"));
  EXPECT_TRUE(fs::exists(dir + "/k4/logs/agents_0-3.log"));
  // DDS Security: one identity per process, allowed the partitions of its two robots.
  if (!wire::SecurityPluginDir().empty()) {
    ASSERT_TRUE(run(Config(dir, "formation_opposite.yaml", Deployment(2), "secure"), "secure",
                    {"--secure"}));
    const nlohmann::json m = ReadJson(dir + "/secure/metrics.json");
    EXPECT_EQ(m["processes"], 3);
    ExpectCleanDdsRun(m, "secure");
    ExpectSameResults(dir + "/secure", dir + "/inproc", "secure K=2 vs inproc");
    EXPECT_TRUE(fs::exists(dir + "/secure/security/agents_2-3/cert.pem"));
    EXPECT_FALSE(fs::exists(dir + "/secure/security/agent_2"));
  }
  fs::remove_all(dir);
}

// 64 robots in two processes of 32 (scale_64's deployment): each process's commands leave as
// one batched message and the consensus exchange inside a formation never touches DDS; the run
// still equals the in-process one. One short episode (40 ticks) keeps it to seconds.
TEST(SwarmHosts, SixtyFourRobotsInTwoProcessesPlayTheInprocRunByteForByte) {
  const std::string dir = MakeTempDir("hosts-64");
  const std::string config = Config(dir, "scale_64.yaml", "", "s64");
  std::string text = ReadFile(config);
  const std::string from = "max_steps: 500";
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "max_steps: 40");
  std::ofstream(config) << text;
  for (const std::string transport : {"inproc", "dds"}) {
    const ProcessResult r = Swarm({"run", config, "--out", dir + "/" + transport, "--episodes",
                                   "1", "--policy", "consensus", "--transport", transport});
    ASSERT_EQ(r.exit_code, 0) << transport << ": " << r.output;
  }
  const nlohmann::json m = ReadJson(dir + "/dds/metrics.json");
  EXPECT_EQ(m["dds"]["peak_command_writers"], 2);
  // Consensus is sharded (core/formation/world_shard.hpp): each process read its own shard's
  // writer (robots 0-31 and 32-63), and the whole snapshot went to the monitor only.
  EXPECT_TRUE(fs::exists(dir + "/dds/logs/identities/world_state_0.guid"));
  EXPECT_TRUE(fs::exists(dir + "/dds/logs/identities/world_state_32.guid"));
  EXPECT_EQ(m["dds"]["peak_world_state_readers"], 3);
  ExpectCleanDdsRun(m, "scale_64");
  ExpectSameResults(dir + "/dds", dir + "/inproc", "scale_64 K=32 vs inproc");
  fs::remove_all(dir);
}

// formation_opposite with the small, fast learner of swarm_learning_test.cpp, two robots per
// process.
std::string LearningConfig(const std::string& dir) {
  std::string text = ReadFile(kScenarios + "formation_opposite.yaml");
  const std::string from = "policy: consensus";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, from.size(), "policy: bnl-ids");
  text += "learning:\n  hidden_sizes: [32, 32]\n  batch_size: 32\n  learning_starts: 50\n"
          "  replay_capacity: 5000\n  refit_samples: 2000\n  publish_every_episodes: 1\n"
          "  checkpoint_every_episodes: 2\n  sync_timeout_s: 60\n" +
          Deployment(2);
  const std::string path = dir + "/learn.yaml";
  std::ofstream(path) << text;
  return path;
}

// True when one line of `text` holds every one of `words`.
bool HasLine(const std::string& text, const std::vector<std::string>& words) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    bool all = true;
    for (const std::string& w : words) all = all && line.find(w) != std::string::npos;
    if (all) return true;
  }
  return false;
}

TEST(SwarmHosts, LearningWithTwoRobotsPerProcessEqualsInproc) {
  const std::string dir = MakeTempDir("hosts-learn");
  const std::string config = LearningConfig(dir);
  const ProcessResult dds = Swarm({"run", config, "--out", dir + "/dds", "--episodes", "4"});
  ASSERT_EQ(dds.exit_code, 0) << dds.output;
  const ProcessResult inproc = Swarm(
      {"run", config, "--out", dir + "/inproc", "--episodes", "4", "--transport", "inproc"});
  ASSERT_EQ(inproc.exit_code, 0) << inproc.output;
  const nlohmann::json m = ReadJson(dir + "/dds/metrics.json");
  EXPECT_EQ(m["processes"], 4);  // world + 2 agent processes + learner
  ExpectCleanDdsRun(m, "bnl-ids, K=2");
  EXPECT_EQ(m["learner"]["final_version"], 4);
  // Every robot has its own policy, installed from its process's one model reader: each
  // installed the last version.
  for (const auto& [log, robots] : {std::pair{"agents_0-1", std::vector<int>{0, 1}},
                                    std::pair{"agents_2-3", std::vector<int>{2, 3}}}) {
    const std::string text = ReadFile(dir + "/dds/logs/" + log + ".log");
    for (int r : robots) {
      EXPECT_TRUE(
          HasLine(text, {"agent " + std::to_string(r) + ": ", "model installs (version 3)"}))
          << log << ", robot " << r << ":\n"
          << text;
    }
  }
  EXPECT_FALSE(ReadFile(dir + "/dds/decisions.csv").empty());
  // A learned policy reads every body (the observation's k nearest, the safety shield): the
  // world_state shard is off, every process reads the whole snapshot.
  EXPECT_TRUE(fs::exists(dir + "/dds/logs/identities/world_state.guid"));
  EXPECT_FALSE(fs::exists(dir + "/dds/logs/identities/world_state_0.guid"));
  EXPECT_FALSE(fs::exists(dir + "/dds/logs/identities/world_state_2.guid"));
  ExpectSameResults(dir + "/dds", dir + "/inproc", "bnl-ids K=2 vs inproc");
  EXPECT_TRUE(ReadFile(dir + "/dds/checkpoints/policy.ckpt") ==
              ReadFile(dir + "/inproc/checkpoints/policy.ckpt"));
  fs::remove_all(dir);
}

TEST(SwarmHosts, KilledHostProcessIsRestartedWithAllItsRobots) {
  const std::string dir = MakeTempDir("hosts-kill");
  const std::string out = dir + "/out";
  Process swarm({kSwarm, "run", Config(dir, "formation_no_obstacles.yaml", Deployment(2), "k2"),
                 "--out", out, "--progress", "off", "--episodes", "40"});
  WaitForText(out + "/logs/world.log", "matched and ready", seconds(60));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::vector<pid_t> victims =
      ChildPids(swarm.pid(), {"swarm-agent", "--robot-id 2 ", "--robots 2"});
  ASSERT_EQ(victims.size(), 1u);
  ASSERT_EQ(kill(victims[0], SIGKILL), 0);
  const ProcessResult r = swarm.Wait(seconds(150));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_GE(m["agent_restarts"].get<int>(), 1);
  EXPECT_EQ(m["episodes"], 40);
  // Both robots of the process came back in the restarted one; the other process never died.
  const std::string log = ReadFile(out + "/logs/agents_2-3.log");
  for (const char* robot : {"agent 2: ", "agent 3: "}) {
    EXPECT_TRUE(HasLine(log, {robot, "rejoining"})) << robot << "\n" << log;
  }
  EXPECT_EQ(ReadFile(out + "/logs/agents_0-1.log").find("rejoining"), std::string::npos);
  const std::string episodes = ReadFile(out + "/episodes.csv");
  EXPECT_FALSE(episodes.empty());
  fs::remove_all(dir);
}

TEST(SwarmHosts, RobotsPerProcessIsValidatedNamingTheField) {
  const std::string dir = MakeTempDir("hosts-bad");
  for (const char* bad : {"0", "-2", "two", "1.5"}) {
    const std::string path =
        Config(dir, "formation_no_obstacles.yaml",
               std::string("deployment:\n  robots_per_process: ") + bad + "\n", "bad");
    const ProcessResult v = RunProcess({kSwarm, "validate", path}, seconds(20));
    EXPECT_EQ(v.exit_code, 2) << bad << ": " << v.output;
    EXPECT_NE(v.output.find("deployment.robots_per_process"), std::string::npos)
        << bad << ": " << v.output;
    const std::string out = dir + "/out";
    const ProcessResult r = RunProcess({kSwarm, "run", path, "--out", out}, seconds(20));
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << bad << ": the run folder was created";
  }
  // More robots per process than robots: one process holds them all.
  const ProcessResult big = RunProcess(
      {kSwarm, "validate", Config(dir, "formation_no_obstacles.yaml", Deployment(100), "big")},
      seconds(20));
  EXPECT_EQ(big.exit_code, 0) << big.output;
  // swarm-agent refuses robots outside the scenario before it joins any domain.
  const ProcessResult agent = RunProcess(
      {kBin + "swarm-agent", "--config", kScenarios + "formation_no_obstacles.yaml", "--robot-id",
       "3", "--robots", "2", "--domain", "0", "--run-id", "1", "--identities", dir},
      seconds(20));
  EXPECT_EQ(agent.exit_code, 2) << agent.output;
  EXPECT_NE(agent.output.find("--robot-id"), std::string::npos) << agent.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
