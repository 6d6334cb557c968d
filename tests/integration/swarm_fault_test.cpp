// Faults a real swarm meets, over loopback DDS (issue 8): a hung agent (stopped, or running but
// deadlocked) is detected, killed and restarted while its robot is held safely; a killed world
// is restarted and the run still holds every episode exactly once, byte for byte the
// undisturbed run; SIGINT leaves metrics.json of
// the finished episodes, marked interrupted, and their replay.html and plot, over DDS and in
// process; under 1 % packet loss a run is its in-process twin, and at 5 % any divergence from it
// is counted.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kSmall =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_no_obstacles.yaml";

// The episode numbers of episodes.csv, in file order.
std::vector<int> EpisodeNumbers(const std::string& path) {
  std::istringstream in(ReadFile(path));
  std::string line;
  std::getline(in, line);
  std::vector<int> out;
  while (std::getline(in, line)) out.push_back(std::stoi(line.substr(0, line.find(','))));
  return out;
}

std::vector<int> Range(int n) {
  std::vector<int> v;
  for (int i = 0; i < n; ++i) v.push_back(i);
  return v;
}

// Waits until episodes.csv of `out` has at least `rows` episodes.
void WaitForEpisodes(const std::string& out, std::size_t rows, seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (EpisodeNumbers(out + "/episodes.csv").size() < rows) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "episodes never reached " << rows;
    std::this_thread::sleep_for(milliseconds(20));
  }
}

// The n-th line of `path` that contains `text` has appeared (n from 1).
bool HasNthLine(const std::string& path, const std::string& text, int n) {
  std::istringstream in(ReadFile(path));
  int seen = 0;
  for (std::string line; std::getline(in, line);) seen += line.find(text) != std::string::npos;
  return seen >= n;
}

// A hung agent (SIGSTOP, never continued) is killed once it has been stopped for 100 ms
// (orchestrator/hung_agent_watch.hpp) and restarted; the replacement rejoins and answers, often
// within the world's command wait of the very tick the stop stalled (then nothing is held at all),
// else the world holds its robot until then. safe_hold_robots lists the robots still held when
// the run ends, so the run must outlast the replacement: 200 episodes last 4-20 s here, the
// replacement takes 0.25-0.3 s (docs/benchmarks_faults.md).
TEST(SwarmFaults, HungAgentIsKilledAndRestartedWhileItsRobotIsHeld) {
  const std::string dir = MakeTempDir("hung");
  const std::string out = dir + "/dds";
  Process swarm({kSwarm, "run", kSmall, "--out", out, "--progress", "off", "--episodes", "200"});
  WaitForText(out + "/logs/world.log", "matched and ready", seconds(60));
  const std::vector<pid_t> victims = ChildPids(swarm.pid(), {"swarm-agent", "--robot-id 2 "});
  ASSERT_EQ(victims.size(), 1u);
  ASSERT_EQ(kill(victims[0], SIGSTOP), 0);  // hangs for good: never continued
  const auto stopped = std::chrono::steady_clock::now();
  // The replacement announces itself ("agent 2: ready", the log's second such line).
  const auto give_up = stopped + seconds(60);
  while (!HasNthLine(out + "/logs/agent_2.log", "agent 2: ready", 2) &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(milliseconds(10));
  }
  const double replaced_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count();
  const ProcessResult r = swarm.Wait(seconds(120));
  kill(victims[0], SIGKILL);  // in case the run failed to
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Tolerated: 2 s from SIGSTOP to the replacement's readiness. It takes 0.25-0.3 s here, idle
  // or loaded (100 ms stopped, 100 ms restart backoff, start and rediscovery); the watch before
  // issue 21 needed at least 2.5 s (the world flags a robot after 2 missed ticks of 500 ms, the
  // orchestrator killed 1.5 s later), so a return to it fails here.
  EXPECT_LT(replaced_s, 2.0) << "SIGSTOP to the replacement's readiness";
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_EQ(m["episodes"], 200);
  // Under heavy load the replacement can be slow enough to be killed once more (the held rule)
  // before it answers, so more than one kill is allowed.
  EXPECT_GE(m["dds"]["hung_agents_killed"].get<int>(), 1);
  EXPECT_GE(m["agent_restarts"].get<int>(), 1);
  EXPECT_EQ(m["dds"]["safe_hold_robots"], nlohmann::json::array());
  EXPECT_NE(r.output.find("agent_2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stopped (SIGSTOP)"), std::string::npos) << r.output;
  // Whatever the hang cost is counted: the run is its in-process twin, or metrics.json says
  // what parted it (held commands, states left out of Eq. 13).
  const ProcessResult twin = RunProcess({kSwarm, "run", kSmall, "--out", dir + "/inproc",
                                         "--progress", "off", "--episodes", "200",
                                         "--transport", "inproc"},
                                        seconds(120));
  ASSERT_EQ(twin.exit_code, 0) << twin.output;
  const bool same =
      ReadFile(out + "/trajectories.csv") == ReadFile(dir + "/inproc/trajectories.csv");
  const int counted = m["dds"]["held_commands"].get<int>() +
                      m["dds"]["missed_neighbour_states"].get<int>();
  EXPECT_TRUE(same || counted > 0) << "the run parted from its twin and no counter says so: "
                                   << m["dds"].dump();
  if (!HasFailure()) fs::remove_all(dir);
}

// A process frozen by the cgroup v1 freezer (every thread stops; its state is D, not T: the
// SIGSTOP rule does not see it, as it would not see a deadlock), thawed once a SIGKILL is pending
// so that it dies as a deadlocked process would (a frozen v1 task keeps the SIGKILL pending).
class Frozen {
 public:
  static bool Available() { return access("/sys/fs/cgroup/freezer", W_OK) == 0; }
  explicit Frozen(pid_t pid)
      : pid_(pid), dir_("/sys/fs/cgroup/freezer/bnl-test-" + std::to_string(getpid())) {
    fs::create_directory(dir_);
    std::ofstream(dir_ / "cgroup.procs") << pid;
    std::ofstream(dir_ / "freezer.state") << "FROZEN";
    thaw_ = std::thread([this] {
      while (!done_ && !KillPending()) std::this_thread::sleep_for(milliseconds(2));
      std::ofstream(dir_ / "freezer.state") << "THAWED";
    });
  }
  ~Frozen() {
    done_ = true;
    thaw_.join();
    std::error_code ec;
    for (int i = 0; i < 500 && !fs::remove(dir_, ec); ++i) {
      std::this_thread::sleep_for(milliseconds(10));
    }
  }
  Frozen(const Frozen&) = delete;
  Frozen& operator=(const Frozen&) = delete;

 private:
  bool KillPending() const {
    std::istringstream in(ReadFile("/proc/" + std::to_string(pid_) + "/status"));
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("SigPnd:", 0) == 0 || line.rfind("ShdPnd:", 0) == 0) {
        if (std::stoull(line.substr(7), nullptr, 16) & (1ull << (SIGKILL - 1))) return true;
      }
    }
    return !fs::exists("/proc/" + std::to_string(pid_));
  }
  pid_t pid_;
  fs::path dir_;
  std::atomic<bool> done_{false};
  std::thread thaw_;
};

// An agent that runs but no longer answers is replaced by the no-progress rule of
// orchestrator/hung_agent_watch.hpp: 350 ms without an answer while the world waits for it and
// it is not short of CPU.
TEST(SwarmFaults, DeadlockedAgentIsReplacedWithoutWaitingForTheHeldRule) {
  if (!Frozen::Available()) GTEST_SKIP() << "needs the cgroup v1 freezer (root)";
  const std::string dir = MakeTempDir("deadlock");
  const std::string out = dir + "/dds";
  Process swarm({kSwarm, "run", kSmall, "--out", out, "--progress", "off", "--episodes", "200"});
  WaitForText(out + "/logs/world.log", "matched and ready", seconds(60));
  const std::vector<pid_t> victims = ChildPids(swarm.pid(), {"swarm-agent", "--robot-id 2 "});
  ASSERT_EQ(victims.size(), 1u);
  double replaced_s = 0.0;
  {
    const Frozen frozen(victims[0]);
    const auto hung = std::chrono::steady_clock::now();
    const auto give_up = hung + seconds(60);
    while (!HasNthLine(out + "/logs/agent_2.log", "agent 2: ready", 2) &&
           std::chrono::steady_clock::now() < give_up) {
      std::this_thread::sleep_for(milliseconds(10));
    }
    replaced_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - hung).count();
  }
  const ProcessResult r = swarm.Wait(seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Tolerated: 2 s from the freeze to the replacement's readiness. It takes about 0.6 s on a
  // loaded machine (docs/benchmarks_faults.md: up to 20 ms until the watch sees the agent behind,
  // 350 ms, the 100 ms restart backoff, start and rediscovery); only the held rule would need at
  // least 2.5 s (2 missed ticks of 500 ms, then 1.5 s held), so it fails here. A starved machine
  // can push the kill to the held rule (the CPU condition): then this fails, naming the rule.
  EXPECT_LT(replaced_s, 2.0) << r.output;
  EXPECT_NE(r.output.find("deadlocked or livelocked"), std::string::npos) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_EQ(m["episodes"], 200);
  EXPECT_GE(m["dds"]["hung_agents_killed"].get<int>(), 1);
  EXPECT_EQ(m["dds"]["safe_hold_robots"], nlohmann::json::array());
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(SwarmFaults, KilledWorldIsRestartedAndEveryEpisodeIsOnDiskOnce) {
  const std::string dir = MakeTempDir("world-kill");
  const std::string out = dir + "/dds";
  Process swarm({kSwarm, "run", kSmall, "--out", out, "--progress", "off", "--episodes", "30",
                 "--seed", "5"});
  WaitForEpisodes(out, 3, seconds(60));
  const std::vector<pid_t> world = ChildPids(swarm.pid(), {"swarm-world"});
  ASSERT_EQ(world.size(), 1u);
  ASSERT_EQ(kill(world[0], SIGKILL), 0);
  const ProcessResult r = swarm.Wait(seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_GE(m["world_restarts"].get<int>(), 1);
  EXPECT_EQ(m["episodes"], 30);
  EXPECT_EQ(EpisodeNumbers(out + "/episodes.csv"), Range(30));
  EXPECT_NE(ReadFile(out + "/logs/world.log").find("recovering"), std::string::npos);
  // Episodes are seeded: the recovered run is the undisturbed one, byte for byte.
  const ProcessResult ref = RunProcess({kSwarm, "run", kSmall, "--out", dir + "/ref", "--progress",
                                        "off", "--episodes", "30", "--seed", "5", "--transport",
                                        "inproc"},
                                       seconds(60));
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  EXPECT_TRUE(ReadFile(out + "/trajectories.csv") == ReadFile(dir + "/ref/trajectories.csv"));
  EXPECT_EQ(ReadFile(out + "/episodes.csv"), ReadFile(dir + "/ref/episodes.csv"));
  fs::remove_all(dir);
}

// SIGINT after a few episodes: exit 130, metrics.json of exactly the episodes on disk.
void ExpectInterruptedRunKeepsItsEpisodes(const std::string& transport) {
  const std::string out = MakeTempDir("sigint-" + transport);
  Process swarm({kSwarm, "run", kSmall, "--out", out, "--progress", "off", "--episodes", "100000",
                 "--transport", transport});
  WaitForEpisodes(out, 2, seconds(60));
  ASSERT_EQ(kill(swarm.pid(), SIGINT), 0);
  const ProcessResult r = swarm.Wait(seconds(30));
  EXPECT_EQ(r.exit_code, 130) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_EQ(m["interrupted"], true);
  const std::vector<int> on_disk = EpisodeNumbers(out + "/episodes.csv");
  EXPECT_GE(on_disk.size(), 2u);
  EXPECT_EQ(m["episodes"].get<std::size_t>(), on_disk.size());
  EXPECT_EQ(on_disk, Range(static_cast<int>(on_disk.size())));
  EXPECT_TRUE(ChildPids(swarm.pid(), {"swarm-"}).empty());
  // The report step runs for an interrupted run too: the replay page and the plot (or the plot
  // log's reason for skipping it, on a machine without matplotlib).
  EXPECT_TRUE(fs::exists(out + "/replay.html")) << r.output;
  EXPECT_TRUE(fs::exists(out + "/plots/trajectories.png") ||
              ReadFile(out + "/logs/plot.log").find("plot skipped") != std::string::npos)
      << ReadFile(out + "/logs/plot.log");
  fs::remove_all(out);
}

TEST(SwarmFaults, SigintOverDdsLeavesMetricsOfTheFinishedEpisodes) {
  ExpectInterruptedRunKeepsItsEpisodes("dds");
}

TEST(SwarmFaults, SigintInProcessLeavesMetricsOfTheFinishedEpisodes) {
  ExpectInterruptedRunKeepsItsEpisodes("inproc");
}

// Packet loss (Cyclone's XmitLossiness on every process): the run finishes. At 1 % it is byte
// for byte its in-process twin with nothing held or missed (the resend rule of world_node.hpp);
// at 5 % it is that twin, or the counters say why not. Bench: docs/benchmarks_faults.md.
TEST(SwarmFaults, UnderPacketLossTheRunFinishesAndEveryDivergenceIsCounted) {
  const std::string dir = MakeTempDir("loss");
  const ProcessResult twin = RunProcess({kSwarm, "run", kSmall, "--out", dir + "/inproc",
                                         "--progress", "off", "--transport", "inproc"},
                                        seconds(60));
  ASSERT_EQ(twin.exit_code, 0) << twin.output;
  for (int per_mille : {10, 50}) {
    const std::string config = dir + "/loss_" + std::to_string(per_mille) + ".yaml";
    std::ofstream(config) << ReadFile(kSmall)
                          << "\nruntime:\n  test_loss_per_mille: " << per_mille << "\n";
    const std::string out = dir + "/dds_" + std::to_string(per_mille);
    const ProcessResult r =
        RunProcess({kSwarm, "run", config, "--out", out, "--progress", "off"}, seconds(180));
    ASSERT_EQ(r.exit_code, 0) << per_mille << " per mille\n" << r.output;
    EXPECT_EQ(EpisodeNumbers(out + "/episodes.csv"), Range(3)) << per_mille;
    const nlohmann::json dds = ReadJson(out + "/metrics.json")["dds"];
    const bool same =
        ReadFile(out + "/trajectories.csv") == ReadFile(dir + "/inproc/trajectories.csv");
    const int counted =
        dds["held_commands"].get<int>() + dds["missed_neighbour_states"].get<int>();
    if (per_mille == 10) {
      EXPECT_TRUE(same) << dds.dump();
      EXPECT_EQ(counted, 0) << dds.dump();
    }
    EXPECT_TRUE(same || counted > 0) << per_mille << " per mille: the run parted from its twin "
                                     << "and no counter says so: " << dds.dump();
  }
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
