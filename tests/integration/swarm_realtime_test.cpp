// Realtime mode over loopback DDS (issue 21): after an overrun the world's clock restarts its
// schedule (idl/realtime_clock.hpp), so the ticks after it still wait a period for commands.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "process_runner.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kSwarm = std::string(BNL_BINARY_DIR) + "/bin/swarm";
const std::string kSmall =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_no_obstacles.yaml";

// The world is stopped (SIGSTOP) for 1 s in the middle of a realtime run at 20 ticks/s, and
// continued: the tick in progress then starts 20 periods late. Before issue 21 the clock kept
// its old phase, so each of the next 20 ticks had a deadline already in the past and the world
// stepped it at once, holding the commands of all 4 robots (about 80 held commands). Now the
// overrun restarts the schedule and every later tick waits its period.
TEST(SwarmRealtime, CommandsAreNotHeldAfterAnOverrun) {
  const std::string dir = MakeTempDir("realtime-overrun");
  const std::string config = dir + "/realtime.yaml";
  std::ofstream(config) << ReadFile(kSmall) << "\nruntime:\n  mode: realtime\n  tick_hz: 20\n";
  // 3 episodes of about 58 ticks: about 9 s at 20 ticks/s.
  Process swarm({kSwarm, "run", config, "--out", dir + "/out", "--progress", "off", "--episodes",
                 "3"});
  WaitForText(dir + "/out/logs/world.log", "matched and ready", seconds(60));
  std::this_thread::sleep_for(milliseconds(500));
  const std::vector<pid_t> world = ChildPids(swarm.pid(), {"swarm-world"});
  ASSERT_EQ(world.size(), 1u);
  ASSERT_EQ(kill(world[0], SIGSTOP), 0);
  std::this_thread::sleep_for(seconds(1));
  ASSERT_EQ(kill(world[0], SIGCONT), 0);
  const ProcessResult r = swarm.Wait(seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string log = ReadFile(dir + "/out/logs/world.log");
  std::smatch overruns;
  ASSERT_TRUE(std::regex_search(log, overruns, std::regex("realtime: (\\d+) overruns"))) << log;
  EXPECT_GE(std::stoi(overruns[1]), 1) << "the stop made no overrun: the test proves nothing";
  const nlohmann::json m = ReadJson(dir + "/out/metrics.json");
  EXPECT_EQ(m["episodes"], 3);
  // Tolerated: up to 2 ticks' worth (8 commands). A 50 ms period is ample for an answer here
  // (tick latency p99 about 11 ms with a loaded machine), but a process descheduled for a period
  // misses it; the broken clock held about 80.
  EXPECT_LE(m["dds"]["held_commands"].get<int>(), 8) << m.dump();
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
