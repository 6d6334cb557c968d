// The learning loop over loopback DDS (issue 6): agents act with the learned policy and stream
// experience, the learner trains and broadcasts versions, sync mode equals the in-process twin
// byte for byte, a restarted agent or learner rejoins, checkpoints resume runs and evaluate
// frozen policies, averaged checkpoints evaluate like any other, and bad checkpoints are
// refused before anything starts.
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
#include <vector>

#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kOpposite = std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_opposite.yaml";

// formation_opposite with a small, fast learner: it trains and publishes after every episode.
std::string LearningConfig(const std::string& dir, const std::string& policy = "bnl-ids",
                           const std::string& extra = "") {
  std::string text = ReadFile(kOpposite);
  const std::string from = "policy: consensus";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, from.size(), "policy: " + policy);
  text += "learning:\n  hidden_sizes: [32, 32]\n  batch_size: 32\n  learning_starts: 50\n"
          "  replay_capacity: 5000\n  refit_samples: 2000\n  publish_every_episodes: 1\n"
          "  checkpoint_every_episodes: 2\n  sync_timeout_s: 60\n" +
          extra;
  const std::string path = dir + "/learn.yaml";
  std::ofstream(path) << text;
  return path;
}

// Column `col` (0-based) of every data row of a CSV file, as text.
std::vector<std::string> Column(const std::string& path, std::size_t col) {
  std::istringstream in(ReadFile(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t i = 0; i <= col; ++i) std::getline(cells, cell, ',');
    out.push_back(cell);
  }
  return out;
}

TEST(SwarmLearning, SyncModeOverDdsEqualsInprocAndTheLoopTurns) {
  const std::string dir = MakeTempDir("learn-eq");
  const std::string config = LearningConfig(dir);
  const ProcessResult dds = Swarm({"run", config, "--out", dir + "/dds", "--episodes", "4"});
  ASSERT_EQ(dds.exit_code, 0) << dds.output;
  const ProcessResult inproc = Swarm(
      {"run", config, "--out", dir + "/inproc", "--episodes", "4", "--transport", "inproc"});
  ASSERT_EQ(inproc.exit_code, 0) << inproc.output;

  const nlohmann::json m = ReadJson(dir + "/dds/metrics.json");
  EXPECT_EQ(m["processes"], 6);  // world + 4 agents + learner
  EXPECT_EQ(m["policy"], "bnl-ids");
  EXPECT_EQ(m["learner_restarts"], 0);
  EXPECT_EQ(m["dds"]["held_commands"], 0);
  // Every neighbour state was in time, also at tick 0 when the robots wait for the episode's
  // model (a missing one is left out of Eq. 13 and the runs part).
  EXPECT_EQ(m["dds"]["missed_neighbour_states"], 0);
  EXPECT_EQ(m["dds"]["dropped_samples"], 0);
  EXPECT_EQ(m["agent_restarts"], 0);
  EXPECT_EQ(m["dds"]["unresponsive_events"], 0);
  EXPECT_TRUE(m["dds"]["safe_hold_robots"].empty());
  // Experience reached the learner, it trained and versions advanced: episode e is played with
  // version e (one publication per episode), by every robot (the world records the smallest).
  EXPECT_GT(m["learner"]["transitions"].get<int>(), 100);
  EXPECT_GT(m["learner"]["train_steps"].get<int>(), 0);
  EXPECT_EQ(m["learner"]["final_version"], 4);
  EXPECT_EQ(m["learner"]["incomplete_episodes"], 0);
  EXPECT_EQ(Column(dir + "/dds/episodes.csv", 10),
            (std::vector<std::string>{"0", "1", "2", "3"}));
  for (int i = 0; i < 4; ++i) {
    EXPECT_NE(ReadFile(dir + "/dds/logs/agent_" + std::to_string(i) + ".log")
                  .find("model installs (version 3)"),
              std::string::npos)
        << "agent " << i;
  }
  // Byte for byte the in-process twin: trajectories, episodes and the learner's final models.
  const std::string ta = ReadFile(dir + "/dds/trajectories.csv");
  EXPECT_GT(ta.size(), 1000u);
  EXPECT_TRUE(ta == ReadFile(dir + "/inproc/trajectories.csv"));
  EXPECT_EQ(ReadFile(dir + "/dds/episodes.csv"), ReadFile(dir + "/inproc/episodes.csv"));
  // The agents' decisions (action, zeta) cross DDS unchanged.
  EXPECT_FALSE(ReadFile(dir + "/dds/decisions.csv").empty());
  EXPECT_TRUE(ReadFile(dir + "/dds/decisions.csv") == ReadFile(dir + "/inproc/decisions.csv"));
  EXPECT_TRUE(ReadFile(dir + "/dds/checkpoints/policy.ckpt") ==
              ReadFile(dir + "/inproc/checkpoints/policy.ckpt"));
  fs::remove_all(dir);
}

// Shielding with punishment over DDS (issue 20): the counterfactuals of vetoed actions travel
// in the experience samples, grouped by the agents tick by tick, and the learner still ends with
// the in-process twin's models byte for byte (it stores them when each robot's episode ends).
TEST(SwarmLearning, VetoCounterfactualsOverDdsEqualInproc) {
  const std::string dir = MakeTempDir("learn-veto");
  const std::string config = LearningConfig(
      dir, "bnl-ids",
      "  safety_shield: {enabled: true, horizon_s: 1.0, margin_m: 0.0}\n"
      "  veto_counterfactuals: true\n");
  const ProcessResult dds = Swarm({"run", config, "--out", dir + "/dds", "--episodes", "4"});
  ASSERT_EQ(dds.exit_code, 0) << dds.output;
  const ProcessResult inproc = Swarm(
      {"run", config, "--out", dir + "/inproc", "--episodes", "4", "--transport", "inproc"});
  ASSERT_EQ(inproc.exit_code, 0) << inproc.output;
  // Some veto happened (each one is a counterfactual): the agents' logs count them.
  std::uint64_t vetoes = 0;
  for (int i = 0; i < 4; ++i) {
    const std::string log = ReadFile(dir + "/dds/logs/agent_" + std::to_string(i) + ".log");
    const std::size_t at = log.find(" of them vetoed");
    ASSERT_NE(at, std::string::npos) << "agent " << i;
    const std::size_t start = log.rfind(", ", at) + 2;
    vetoes += std::stoull(log.substr(start, at - start));
  }
  EXPECT_GT(vetoes, 0u);
  EXPECT_EQ(ReadFile(dir + "/dds/episodes.csv"), ReadFile(dir + "/inproc/episodes.csv"));
  EXPECT_TRUE(ReadFile(dir + "/dds/checkpoints/policy.ckpt") ==
              ReadFile(dir + "/inproc/checkpoints/policy.ckpt"));
  fs::remove_all(dir);
}

TEST(SwarmLearning, RestartedAgentGetsTheLatestVersionAtOnce) {
  const std::string dir = MakeTempDir("learn-agent");
  const std::string out = dir + "/out";
  Process swarm({kSwarm, "run", LearningConfig(dir), "--out", out, "--episodes", "30",
                 "--progress", "off"});
  WaitForText(out + "/logs/world.log", "matched and ready", seconds(60));
  // Let a few versions go out, then kill agent 2.
  std::this_thread::sleep_for(seconds(1));
  const std::vector<pid_t> victims = ChildPids(swarm.pid(), {"swarm-agent", "--robot-id 2 "});
  ASSERT_EQ(victims.size(), 1u);
  ASSERT_EQ(kill(victims[0], SIGKILL), 0);
  const ProcessResult r = swarm.Wait(seconds(240));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_GE(m["agent_restarts"].get<int>(), 1);
  EXPECT_EQ(m["episodes"], 30);
  const std::string log = ReadFile(out + "/logs/agent_2.log");
  EXPECT_NE(log.find("rejoining"), std::string::npos);
  // The rejoined agent read the transient-local model and played the last episode with the
  // newest version, like everyone else (the world records the smallest version per episode).
  EXPECT_NE(log.find("(version 29)"), std::string::npos) << log;
  EXPECT_EQ(Column(out + "/episodes.csv", 10).back(), "29");
  fs::remove_all(dir);
}

TEST(SwarmLearning, KilledLearnerIsRestartedFromItsCheckpointAndTheRunFinishes) {
  const std::string dir = MakeTempDir("learn-kill");
  const std::string out = dir + "/out";
  Process swarm({kSwarm, "run", LearningConfig(dir), "--out", out, "--episodes", "14",
                 "--progress", "off"});
  // Wait for the first checkpoint (after 2 episodes), then kill -9 the learner.
  const auto deadline = std::chrono::steady_clock::now() + seconds(120);
  while (!fs::exists(out + "/checkpoints/learner.ckpt")) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "no checkpoint written";
    std::this_thread::sleep_for(milliseconds(50));
  }
  const std::vector<pid_t> victims = ChildPids(swarm.pid(), {"swarm-learner"});
  ASSERT_EQ(victims.size(), 1u);
  ASSERT_EQ(kill(victims[0], SIGKILL), 0);
  const ProcessResult r = swarm.Wait(seconds(300));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_EQ(m["learner_restarts"], 1);
  EXPECT_EQ(m["episodes"], 14);
  EXPECT_TRUE(m["learner"]["resumed"].get<bool>());
  EXPECT_GE(m["learner"]["resumed_at_episode"].get<int>(), 2);
  EXPECT_NE(ReadFile(out + "/logs/learner.log").find("resumed from"), std::string::npos);
  // Versions keep their episode numbering across the restart.
  EXPECT_EQ(m["learner"]["final_version"], 14);
  fs::remove_all(dir);
}

TEST(SwarmLearning, ResumeContinuesARunAndEvalRunsTheFrozenPolicy) {
  const std::string dir = MakeTempDir("learn-resume");
  const std::string config = LearningConfig(dir);
  const std::string out = dir + "/run";
  ASSERT_EQ(Swarm({"run", config, "--out", out, "--episodes", "4", "--transport", "inproc"})
                .exit_code,
            0);
  EXPECT_EQ(ReadJson(out + "/metrics.json")["learner"]["checkpoints"], 2);  // after episodes 2, 4
  const ProcessResult resumed =
      Swarm({"run", "--resume", out, "--episodes", "6", "--transport", "inproc"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(Column(out + "/episodes.csv", 0),
            (std::vector<std::string>{"0", "1", "2", "3", "4", "5"}));
  EXPECT_EQ(ReadJson(out + "/metrics.json")["episodes"], 6);
  // The same 6 episodes trained in one go give the same results: the checkpoint held everything.
  ASSERT_EQ(Swarm({"run", config, "--out", dir + "/whole", "--episodes", "6", "--transport",
                   "inproc"})
                .exit_code,
            0);
  EXPECT_EQ(ReadFile(out + "/episodes.csv"), ReadFile(dir + "/whole/episodes.csv"));
  // Nothing left to resume is a clear error.
  const ProcessResult done = Swarm({"run", "--resume", out, "--transport", "inproc"});
  EXPECT_EQ(done.exit_code, 2) << done.output;
  EXPECT_NE(done.output.find("--episodes"), std::string::npos) << done.output;
  // Editing a training setting in the run's config.yaml before a resume is refused, naming the
  // setting with the checkpoint's value and the config's (the C51 support would change).
  const std::string resolved = ReadFile(out + "/config.yaml");
  const std::string atoms = "\n  atoms: 51\n";
  std::string edited = resolved;
  ASSERT_NE(edited.find(atoms), std::string::npos) << resolved;
  edited.replace(edited.find(atoms), atoms.size(), "\n  atoms: 21\n");
  std::ofstream(out + "/config.yaml") << edited;
  const ProcessResult refused =
      Swarm({"run", "--resume", out, "--episodes", "8", "--transport", "inproc"});
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("learning.atoms = 51; the run's config gives 21"),
            std::string::npos)
      << refused.output;
  std::ofstream(out + "/config.yaml") << resolved;

  // Evaluate the trained policy over DDS and in process: frozen, greedy, the same episodes.
  const std::string ckpt = out + "/checkpoints/policy.ckpt";
  const ProcessResult dds = Swarm({"eval", kOpposite, "--checkpoint", ckpt, "--out",
                                   dir + "/eval-dds", "--episodes", "3", "--seed", "99"});
  ASSERT_EQ(dds.exit_code, 0) << dds.output;
  // The run folder stands for its checkpoints/policy.ckpt.
  const ProcessResult inproc =
      Swarm({"eval", kOpposite, "--checkpoint", out, "--out", dir + "/eval-inproc", "--episodes",
             "3", "--seed", "99", "--transport", "inproc"});
  ASSERT_EQ(inproc.exit_code, 0) << inproc.output;
  const nlohmann::json m = ReadJson(dir + "/eval-dds/metrics.json");
  EXPECT_EQ(m["policy"], "bnl-ids");
  EXPECT_EQ(m["processes"], 6);  // the learner serves the checkpoint
  EXPECT_TRUE(ReadFile(dir + "/eval-dds/trajectories.csv") ==
              ReadFile(dir + "/eval-inproc/trajectories.csv"));
  EXPECT_TRUE(ReadFile(dir + "/eval-dds/decisions.csv") ==
              ReadFile(dir + "/eval-inproc/decisions.csv"));
  EXPECT_EQ(Column(dir + "/eval-dds/episodes.csv", 10),
            (std::vector<std::string>{"6", "6", "6"}));  // the version the checkpoint holds
  fs::remove_all(dir);
}

// The shipped policy (models/README.md) still loads and still avoids the obstacles with this
// code: 20 held-out episodes of each Fig. 7 pattern, in process (equal to DDS, tested above).
// Measured: 20 / 20 / 16 of 20 succeed (opposite / side / spread; consensus alone succeeds in
// 0 / 1.5 / 14 % of 200), so 15 of 20 leaves room for another CPU's float rounding and still
// fails a broken model.
TEST(SwarmLearning, ShippedPolicyAvoidsTheObstaclesOnEveryPattern) {
  const std::string dir = MakeTempDir("learn-shipped");
  const std::string ckpt = std::string(BNL_SOURCE_DIR) + "/models/bnl_ids_formation.ckpt";
  for (const std::string pattern : {"opposite", "side", "spread"}) {
    const std::string config =
        std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_" + pattern + ".yaml";
    const std::string out = dir + "/" + pattern;
    const ProcessResult r = Swarm({"eval", config, "--checkpoint", ckpt, "--out", out,
                                   "--episodes", "20", "--seed", "1001", "--transport", "inproc"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json m = ReadJson(out + "/metrics.json");
    EXPECT_GE(m["success_rate"].get<double>(), 0.85) << pattern;
    EXPECT_LE(m["collision_rate"].get<double>(), 0.15) << pattern;
    // The run adopted the safety shield the checkpoint was trained with (format 3).
    EXPECT_NE(ReadFile(out + "/config.yaml").find("  safety_shield:\n    enabled: true\n"),
              std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(SwarmLearning, AveragedCheckpointsOfAShieldedRunEvaluateWithTheShieldOrWithout) {
  const std::string dir = MakeTempDir("learn-average");
  const std::string config = LearningConfig(
      dir, "bnl-ids", "  safety_shield: {enabled: true, horizon_s: 1.0, margin_m: 0.0}\n");
  const std::string run = dir + "/run";
  ASSERT_EQ(
      Swarm({"run", config, "--out", run, "--episodes", "2", "--transport", "inproc"}).exit_code,
      0);
  fs::copy_file(run + "/checkpoints/policy.ckpt", dir + "/p2.ckpt");
  ASSERT_EQ(Swarm({"run", "--resume", run, "--episodes", "4", "--transport", "inproc"}).exit_code,
            0);
  fs::copy_file(run + "/checkpoints/policy.ckpt", dir + "/p4.ckpt");
  auto average = [&](std::vector<std::string> args) {
    args.insert(args.begin(), {kSwarm, "average"});
    return RunProcess(args, seconds(60));
  };
  const std::string avg = dir + "/avg.ckpt";
  const ProcessResult ok = average({run, dir + "/p2.ckpt", dir + "/p4.ckpt", "--out", avg});
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("the mean of 2 checkpoints"), std::string::npos) << ok.output;
  // The average is a checkpoint of the run like any other: evaluation adopts its shield, and
  // --no-shield turns it off.
  for (const bool shield : {true, false}) {
    std::vector<std::string> args = {"eval", kOpposite, "--checkpoint", avg, "--out",
                                     dir + (shield ? "/eval" : "/eval_off"), "--episodes", "2",
                                     "--seed", "1001", "--transport", "inproc"};
    if (!shield) args.push_back("--no-shield");
    const ProcessResult r = Swarm(args);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string expect =
        std::string("  safety_shield:\n    enabled: ") + (shield ? "true" : "false") + "\n";
    EXPECT_NE(ReadFile(dir + (shield ? "/eval" : "/eval_off") + "/config.yaml").find(expect),
              std::string::npos);
  }
  // Refusals, each exit 2 with one line: --out exists, a part that is no checkpoint, no run.
  std::ofstream(dir + "/junk.ckpt") << "not a checkpoint";
  const std::vector<std::vector<std::string>> bad = {
      {run, dir + "/p2.ckpt", "--out", avg},
      {run, dir + "/junk.ckpt", "--out", dir + "/x.ckpt"},
      {dir + "/nowhere", dir + "/p2.ckpt", "--out", dir + "/y.ckpt"},
      {run, dir + "/p2.ckpt", "--out", dir + "/no/such/folder/z.ckpt"}};
  for (const std::vector<std::string>& args : bad) {
    const ProcessResult r = average(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir + "/x.ckpt"));
  EXPECT_FALSE(fs::exists(dir + "/y.ckpt"));
  fs::remove_all(dir);
}

TEST(SwarmLearning, BadCheckpointsExitTwoWithAClearMessage) {
  const std::string dir = MakeTempDir("learn-bad");
  const std::string config = LearningConfig(dir);
  ASSERT_EQ(Swarm({"run", config, "--out", dir + "/run", "--episodes", "2", "--transport",
                   "inproc"})
                .exit_code,
            0);
  const std::string good = ReadFile(dir + "/run/checkpoints/policy.ckpt");
  ASSERT_GT(good.size(), 1000u);
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  // Another action set of the same size: shapes alone would not catch it.
  std::string scenario_actions = ReadFile(kOpposite);
  const std::size_t at = scenario_actions.find("  formations:");
  ASSERT_NE(at, std::string::npos);
  scenario_actions.insert(at, "  actions:\n    speed_deltas_mps: [-0.2, 0.0, 0.2]\n"
                              "    heading_deltas_rad: [-0.5, -0.2, 0.0, 0.2, 0.5]\n");
  std::ofstream(dir + "/actions.yaml") << scenario_actions;
  struct Case {
    std::string name;
    std::string bytes;  // empty: do not write (missing file)
    std::string config;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"corrupt.ckpt", flipped, kOpposite, "checksum"},
      {"truncated.ckpt", good.substr(0, good.size() / 3), kOpposite, "truncated"},
      {"foreign.ckpt", "PK\x03\x04 not a checkpoint at all", kOpposite, "not a bnl-swarm checkpoint"},
      {"missing.ckpt", "", kOpposite, "no such checkpoint"},
      {"actions.ckpt", good, dir + "/actions.yaml", "actions"},
  };
  for (const Case& c : cases) {
    const std::string path = dir + "/" + c.name;
    if (!c.bytes.empty()) std::ofstream(path, std::ios::binary) << c.bytes;
    const std::string out = dir + "/out-" + c.name;
    const ProcessResult r =
        Swarm({"eval", c.config, "--checkpoint", path, "--out", out, "--transport", "inproc"});
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.name << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.name << ": the run folder was created";
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
