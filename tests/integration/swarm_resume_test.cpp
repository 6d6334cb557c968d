// Interrupt and resume (issue 21, point 4): SIGINT or SIGTERM of `swarm run` writes the final
// checkpoint of the finished episodes in both transports, and `swarm run --resume` afterwards
// plays exactly the episodes of the uninterrupted run (episodes.csv, trajectories.csv and the
// final training checkpoint byte for byte).
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kOpposite =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_opposite.yaml";

// formation_opposite with a small learner that trains after every episode but publishes no new
// model within the run, so every episode after the first is played on a model the agents have
// updated themselves (rank-one posterior updates), wherever the signal lands; and that writes no
// periodic checkpoint within the run: the only checkpoint an interrupted run has is the one its
// interruption wrote. (SwarmLearning.ResumeContinuesARunAndEvalRunsTheFrozenPolicy resumes
// across new versions.)
std::string ResumeConfig(const std::string& dir) {
  std::string text = ReadFile(kOpposite);
  const std::string from = "policy: consensus";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, from.size(), "policy: bnl-ids");
  text += "learning:\n  hidden_sizes: [32, 32]\n  batch_size: 32\n  learning_starts: 50\n"
          "  replay_capacity: 5000\n  refit_samples: 2000\n  publish_every_episodes: 100\n"
          "  checkpoint_every_episodes: 1000\n  sync_timeout_s: 60\n";
  const std::string path = dir + "/resume.yaml";
  std::ofstream(path) << text;
  return path;
}

// Data rows of a CSV file (0 if missing).
int DataRows(const std::string& path) {
  std::istringstream in(ReadFile(path));
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines > 0 ? lines - 1 : 0;
}

// The last line of each process's log in `out`/logs (timestamped): the one that ended late shows
// itself.
std::string LastLogLines(const std::string& out) {
  std::vector<fs::path> logs;
  for (const fs::directory_entry& e : fs::directory_iterator(out + "/logs")) {
    if (e.path().extension() == ".log") logs.push_back(e.path());
  }
  std::sort(logs.begin(), logs.end());
  std::string lines;
  for (const fs::path& log : logs) {
    std::istringstream in(ReadFile(log.string()));
    std::string last;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) last = line;
    }
    lines += log.filename().string() + ": " + last + "\n";
  }
  return lines;
}

// Starts `swarm run` of `episodes` episodes into `out`, sends `signal` once `rows` episodes are
// on disk, and expects the interrupted run's exit (130) and its checkpoint, every process having
// ended by itself soon after STOP.
void RunAndInterrupt(const std::vector<std::string>& run, const std::string& out, int rows,
                     int signal) {
  std::vector<std::string> argv = {kSwarm};
  argv.insert(argv.end(), run.begin(), run.end());
  argv.insert(argv.end(), {"--out", out, "--progress", "off"});
  Process swarm(argv);
  // Generous: a DDS episode takes about a second here, several on a loaded machine.
  const auto deadline = std::chrono::steady_clock::now() + seconds(150);
  while (DataRows(out + "/episodes.csv") < rows) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "fewer than " << rows << " episodes";
    std::this_thread::sleep_for(milliseconds(20));
  }
  ASSERT_EQ(kill(swarm.pid(), signal), 0);
  // Until the run's own processes (world, agents, learner: each has a --run-id; the report's
  // plot scripts have none) have ended.
  const auto signalled = std::chrono::steady_clock::now();
  while (!ChildPids(swarm.pid(), {"swarm-", "--run-id"}).empty() &&
         std::chrono::steady_clock::now() - signalled < seconds(150)) {
    std::this_thread::sleep_for(milliseconds(20));
  }
  const std::chrono::duration<double> processes_took = std::chrono::steady_clock::now() - signalled;
  // Longer than the orchestrator's grace after STOP (60 s with a learner,
  // orchestrator/run_node.cpp) plus its SIGTERM wait (2 s) and the report (the plots: up to 35 s
  // on a loaded machine), so a process that outlives STOP is named by the orchestrator's own
  // note below instead of ending the test as a bare timeout.
  const ProcessResult r = swarm.Wait(seconds(150));
  ASSERT_EQ(r.exit_code, 130) << r.output;
  EXPECT_EQ(r.output.find("of STOP and was killed"), std::string::npos) << r.output;
  // The processes end within 1.7 s of the signal (the learner's drain: 553 stops on a loaded
  // machine, median 1.2 s). One that waits out the 60 s tick-0 wait of sync learning
  // (learning.sync_timeout_s) may end just inside the grace, with no note: 30 s catches it with
  // a margin of over 15 times the slowest stop seen.
  EXPECT_LT(processes_took.count(), 30.0)
      << "the run's processes took " << processes_took.count()
      << " s to end after the signal; the last log line of each:\n"
      << LastLogLines(out) << r.output;
  EXPECT_TRUE(fs::exists(out + "/checkpoints/learner.ckpt")) << r.output;
}

// The interrupted run in `out`, resumed, equals the uninterrupted one in `whole`.
void ExpectResumedEqualsWhole(const std::string& out, const std::string& whole,
                              const std::vector<std::string>& transport, int episodes) {
  std::vector<std::string> resume = {"run", "--resume", out, "--episodes",
                                     std::to_string(episodes)};
  resume.insert(resume.end(), transport.begin(), transport.end());
  const ProcessResult resumed = Swarm(resume);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(DataRows(out + "/episodes.csv"), episodes);
  EXPECT_TRUE(ReadFile(out + "/episodes.csv") == ReadFile(whole + "/episodes.csv"));
  const std::string trajectories = ReadFile(whole + "/trajectories.csv");
  EXPECT_GT(trajectories.size(), 1000u);
  EXPECT_TRUE(ReadFile(out + "/trajectories.csv") == trajectories);
  const ProcessResult cmp = RunProcess({"/usr/bin/cmp", out + "/checkpoints/learner.ckpt",
                                        whole + "/checkpoints/learner.ckpt"},
                                       milliseconds(30000));
  EXPECT_EQ(cmp.exit_code, 0) << cmp.output;
}

TEST(SwarmResume, InterruptedInprocRunResumesToTheUninterruptedResults) {
  const std::string dir = MakeTempDir("resume-inproc");
  const std::string config = ResumeConfig(dir);
  const std::vector<std::string> inproc = {"--transport", "inproc"};
  // 30 episodes take several seconds in process; the signal comes after 4 (polled every 20 ms),
  // well before the end, and lands within an episode or between two.
  RunAndInterrupt({"run", config, "--episodes", "30", "--transport", "inproc"}, dir + "/cut", 4,
                  SIGINT);
  ASSERT_EQ(Swarm({"run", config, "--out", dir + "/whole", "--episodes", "30", "--transport",
                   "inproc"})
                .exit_code,
            0);
  ExpectResumedEqualsWhole(dir + "/cut", dir + "/whole", inproc, 30);
  fs::remove_all(dir);
}

TEST(SwarmResume, TerminatedDdsRunResumesToTheUninterruptedResults) {
  const std::string dir = MakeTempDir("resume-dds");
  const std::string config = ResumeConfig(dir);
  RunAndInterrupt({"run", config, "--episodes", "10"}, dir + "/cut", 4, SIGTERM);
  ASSERT_EQ(Swarm({"run", config, "--out", dir + "/whole", "--episodes", "10"}).exit_code, 0);
  ExpectResumedEqualsWhole(dir + "/cut", dir + "/whole", {}, 10);
  // Each resumed agent process took its robot's updates from the checkpoint.
  for (int i = 0; i < 4; ++i) {
    const std::string log = ReadFile(dir + "/cut/logs/agent_" + std::to_string(i) + ".log");
    EXPECT_NE(log.find("rank-one updates of model version 0"), std::string::npos) << log;
  }
  fs::remove_all(dir);
}

TEST(SwarmResume, LearnerKilledBeforeItsFirstCheckpointRejoinsAtTheWorldsEpisode) {
  const std::string dir = MakeTempDir("resume-kill");
  const std::string out = dir + "/out";
  // A new model every episode, so the world waits at every episode's tick 0 until the learner
  // has learned the last one: the run cannot end without the restarted learner. With
  // sync_timeout_s 120 (the default), a restarted learner that waited for the episodes sent to
  // its predecessor would stall the run for at least that long.
  std::string config = ReadFile(ResumeConfig(dir));
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"sync_timeout_s: 60",
                                                                     "sync_timeout_s: 120"},
                                 {"publish_every_episodes: 100", "publish_every_episodes: 1"}}) {
    ASSERT_NE(config.find(from), std::string::npos) << from;
    config.replace(config.find(from), from.size(), to);
  }
  std::ofstream(dir + "/kill.yaml") << config;
  Process swarm({kSwarm, "run", dir + "/kill.yaml", "--out", out, "--episodes", "12",
                 "--progress", "off"});
  const auto deadline = std::chrono::steady_clock::now() + seconds(150);
  while (DataRows(out + "/episodes.csv") < 3) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "fewer than 3 episodes";
    std::this_thread::sleep_for(milliseconds(20));
  }
  ASSERT_FALSE(fs::exists(out + "/checkpoints/learner.ckpt"));  // none before episode 1000
  const std::vector<pid_t> learner = ChildPids(swarm.pid(), {"swarm-learner"});
  ASSERT_EQ(learner.size(), 1u);
  ASSERT_EQ(kill(learner[0], SIGKILL), 0);
  const auto killed = std::chrono::steady_clock::now();
  // The rest of the run (9 short episodes, the restart, discovery, the plots) takes about 10 s
  // here and under 30 s on a loaded machine; 60 s is half of the one sync timeout a stall costs.
  const ProcessResult r = swarm.Wait(seconds(240));
  const std::chrono::duration<double> after_kill = std::chrono::steady_clock::now() - killed;
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_LT(after_kill.count(), 60.0) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_EQ(m["learner_restarts"], 1);
  EXPECT_EQ(m["episodes"], 12);
  EXPECT_EQ(m["learner"]["episodes_processed"], 12);
  EXPECT_NE(ReadFile(out + "/logs/learner.log").find("learner: joined the run at episode"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
