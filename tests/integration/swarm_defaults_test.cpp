// What swarm chooses when the user leaves it out (issue 22, points 3 and 4): `swarm eval`
// without --seed takes a seed the checkpoint was not trained with and says which; a learning
// run draws its own plots/training_curves.png; `swarm run --resume` without --episodes plays to
// the experiment's own episode count, not to the --episodes the run was started with.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

const std::string kOpposite =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_opposite.yaml";
const std::string kShipped = std::string(BNL_SOURCE_DIR) + "/models/bnl_ids_formation.ckpt";

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

int DataRows(const std::string& path) {
  std::istringstream in(ReadFile(path));
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines > 0 ? lines - 1 : 0;
}

// formation_opposite (run.seed 1, run.episodes 5) learned by a small BNL-IDS learner that
// checkpoints after every episode.
std::string LearningConfig(const std::string& dir) {
  std::string text = ReadFile(kOpposite);
  const std::string from = "policy: consensus";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, from.size(), "policy: bnl-ids");
  text +=
      "learning:\n  hidden_sizes: [32, 32]\n  batch_size: 32\n  learning_starts: 50\n"
      "  replay_capacity: 5000\n  refit_samples: 2000\n  checkpoint_every_episodes: 1\n";
  const std::string path = dir + "/learn.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(SwarmDefaults, EvalWithoutSeedAvoidsTheTrainingSeedAndSaysWhich) {
  const std::string dir = MakeTempDir("defaults-eval");
  // The shipped policy was trained with master seed 1, formation_opposite's run.seed.
  const ProcessResult r =
      RunProcess({kSwarm, "eval", kOpposite, "--checkpoint", kShipped, "--out", dir + "/eval",
                  "--episodes", "1", "--transport", "inproc", "--progress", "off"},
                 seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(Has(r.output,
                  "swarm eval: seed 2 (not the config's run.seed 1: the checkpoint was "
                  "trained with seed 1; --seed N chooses another)"))
      << r.output;
  EXPECT_EQ(ReadJson(dir + "/eval/metrics.json")["provenance"]["seed"], 2u);
  // An explicit --seed is taken as it is, with no note.
  const ProcessResult given =
      RunProcess({kSwarm, "eval", kOpposite, "--checkpoint", kShipped, "--out", dir + "/given",
                  "--episodes", "1", "--seed", "1", "--transport", "inproc", "--progress", "off"},
                 seconds(120));
  ASSERT_EQ(given.exit_code, 0) << given.output;
  EXPECT_FALSE(Has(given.output, "swarm eval: seed")) << given.output;
  EXPECT_EQ(ReadJson(dir + "/given/metrics.json")["provenance"]["seed"], 1u);
  fs::remove_all(dir);
}

TEST(SwarmDefaults, ResumeWithoutEpisodesPlaysToTheExperimentsOwnCountAndTheRunDrawsItsCurves) {
  const std::string dir = MakeTempDir("defaults-resume");
  const std::string config = LearningConfig(dir);
  const std::string out = dir + "/run";
  const ProcessResult first = RunProcess({kSwarm, "run", config, "--out", out, "--episodes", "2",
                                          "--transport", "inproc", "--progress", "off"},
                                         seconds(180));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_EQ(DataRows(out + "/episodes.csv"), 2);
  const nlohmann::json record = ReadJson(out + "/experiment.json");
  EXPECT_EQ(record["config"], config);
  EXPECT_EQ(record["episodes"], 5);
  // The run's own training curves, when /usr/bin/python3 has matplotlib; else it says so.
  if (RunProcess({"/usr/bin/python3", "-c", "import matplotlib"}, seconds(60)).exit_code == 0) {
    EXPECT_TRUE(fs::exists(out + "/plots/training_curves.png")) << first.output;
  } else {
    EXPECT_TRUE(Has(first.output, "plots/training_curves.png not drawn")) << first.output;
  }

  // config.yaml holds the override (2), the resume plays on to the experiment's 5.
  const ProcessResult resumed = RunProcess(
      {kSwarm, "run", "--resume", out, "--transport", "inproc", "--progress", "off"}, seconds(180));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(DataRows(out + "/episodes.csv"), 5);
  EXPECT_EQ(ReadJson(out + "/metrics.json")["provenance"]["episodes"], 5);
  // Nothing left to play: refused, naming the count.
  const ProcessResult again = RunProcess(
      {kSwarm, "run", "--resume", out, "--transport", "inproc", "--progress", "off"}, seconds(60));
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_TRUE(Has(again.output, "at episode 5 of 5")) << again.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
