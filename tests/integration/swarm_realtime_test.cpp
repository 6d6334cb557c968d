// Realtime mode over loopback DDS (issue 21): after an overrun the world's clock restarts its
// schedule (idl/realtime_clock.hpp), so the ticks after it still wait a period for commands;
// in sync learning tick 0 waits for the agents' model (world_sim/command_deadline.hpp).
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
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kScenarios = std::string(BNL_SOURCE_DIR) + "/configs/scenarios/";
const std::string kSmall = kScenarios + "formation_no_obstacles.yaml";

// `text` with its first `from` replaced by `to` (which must be there).
std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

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

// Sync learning in realtime mode: tick 0 of every episode waits until the agents hold the
// episode's model (the learner trains between episodes), as in lockstep. Before issue 21 the
// world gave tick 0 one period, held every robot's tick-0 command, and the wait it could not
// see left the clock behind for the ticks after it: 132 held commands in 4 episodes here. Now
// the tick after each model wait is an overrun that restarts the schedule.
TEST(SwarmRealtime, SyncLearningTickZeroWaitsForTheModel) {
  const std::string dir = MakeTempDir("realtime-sync");
  std::string text = ReadFile(kScenarios + "formation_opposite.yaml");
  text = Replaced(text, "policy: consensus", "policy: bnl-ids");
  text = Replaced(text, "mode: lockstep", "mode: realtime");
  text = Replaced(text, "tick_hz: 50", "tick_hz: 20");
  text += "learning:\n  hidden_sizes: [32, 32]\n  batch_size: 32\n  learning_starts: 50\n"
          "  replay_capacity: 5000\n  refit_samples: 2000\n  publish_every_episodes: 1\n"
          "  checkpoint_every_episodes: 2\n  sync_timeout_s: 60\n";
  std::ofstream(dir + "/learn.yaml") << text;
  const ProcessResult r = RunProcess({kSwarm, "run", dir + "/learn.yaml", "--out", dir + "/out",
                                      "--progress", "off", "--episodes", "4"},
                                     seconds(180));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = ReadJson(dir + "/out/metrics.json");
  EXPECT_EQ(m["episodes"], 4);
  // Tolerated: 2 ticks' worth of the 4 learning robots (8): a 50 ms period is ample for an
  // answer, but a loaded machine may miss one now and then; the old rule held 132.
  EXPECT_LE(m["dds"]["held_commands"].get<int>(), 8) << m.dump();
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
