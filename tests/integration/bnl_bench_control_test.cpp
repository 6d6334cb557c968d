// `bnl-bench control` as a user runs it: a tiny DDPG and BDDPG run writes summary.json,
// curves.csv, training_curves.csv and the return plot with the `mdp` contract, and bad input gets one clear line,
// exit status 2 and no output folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "process_runner.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

const std::string kBench = std::string(BNL_BINARY_DIR) + "/bin/bnl-bench";

ProcessResult Control(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kBench, "control"};
  argv.insert(argv.end(), args.begin(), args.end());
  return RunProcess(argv, seconds(120));
}

TEST(BnlBenchControl, TinyRunWritesSummaryAndCurves) {
  for (const std::string algo : {"ddpg", "bddpg"}) {
    const fs::path out = fs::path(MakeTempDir("control_ok")) / "run";
    const ProcessResult r =
        Control({"--env", "Pendulum-v1", "--algo", algo, "--steps", "400", "--seeds", "2",
                 "--eval-interval", "200", "--eval-episodes", "1", "--progress", "off", "--out",
                 out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json s = nlohmann::json::parse(ReadFile((out / "summary.json").string()));
    EXPECT_EQ(s.at("algo"), algo);
    EXPECT_EQ(s.at("env"), "Pendulum-v1");
    EXPECT_EQ(s.at("steps"), 400);
    ASSERT_EQ(s.at("per_seed").size(), 2u);
    double sum = 0.0;
    for (const auto& seed : s.at("per_seed")) {
      const double ret = seed.at("final_return").get<double>();
      // Pendulum's reward per step is in [-16.3, 0], 200 steps per episode.
      EXPECT_LE(ret, 0.0);
      EXPECT_GE(ret, -16.3 * 200);
      sum += ret;
    }
    EXPECT_NEAR(s.at("final_mean").get<double>(), sum / 2, 1e-9);
    EXPECT_EQ(s.at("config").at("bayesian").get<bool>(), algo == "bddpg");
    if (algo == "bddpg") {
      EXPECT_GE(s.at("per_seed")[0].at("posterior_refits").get<int>(), 1);
    }

    std::istringstream csv(ReadFile((out / "curves.csv").string()));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "step,mean,std,train_seconds_mean,seed_0,seed_1");
    std::vector<int> steps;
    while (std::getline(csv, line)) steps.push_back(std::stoi(line.substr(0, line.find(','))));
    EXPECT_EQ(steps, (std::vector<int>{200, 400}));
    // What exploration found: one 200-step training episode ends in each interval, so every
    // row holds each seed's behaviour-policy return, in Pendulum's range.
    std::istringstream training(ReadFile((out / "training_curves.csv").string()));
    std::getline(training, line);
    EXPECT_EQ(line, "step,mean,std,train_seconds_mean,seed_0,seed_1");
    int rows = 0;
    while (std::getline(training, line)) {
      ++rows;
      std::vector<double> cells;
      std::istringstream row(line);
      for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
      ASSERT_EQ(cells.size(), 6u) << line;
      for (std::size_t seed = 4; seed < 6; ++seed) {
        EXPECT_TRUE(std::isfinite(cells[seed])) << line;
        EXPECT_LE(cells[seed], 0.0) << line;
        EXPECT_GE(cells[seed], -16.3 * 200) << line;
      }
    }
    EXPECT_EQ(rows, 2);
    // The return curve is drawn into the folder (tools/plot_mdp.py; CI's python3 has matplotlib).
    EXPECT_GT(fs::file_size(out / "plots" / "returns.png"), 1000u);
    fs::remove_all(out.parent_path());
  }
}

TEST(BnlBenchControl, HalfCheetahRunsOnMuJoCo) {
  const fs::path out = fs::path(MakeTempDir("control_cheetah")) / "run";
  const ProcessResult r =
      Control({"--env", "HalfCheetah-v4", "--algo", "bddpg", "--steps", "300", "--seeds", "1",
               "--eval-interval", "300", "--eval-episodes", "1", "--progress", "off", "--out",
               out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(ReadFile((out / "summary.json").string()));
  EXPECT_EQ(s.at("env"), "HalfCheetah-v4");
  const double ret = s.at("per_seed")[0].at("final_return").get<double>();
  // One 1000-step episode; the control cost alone is at most 0.6 per step, and an untrained
  // policy does not run at 5 m/s for 50 s.
  EXPECT_TRUE(std::isfinite(ret));
  EXPECT_GT(ret, -5000.0);
  EXPECT_LT(ret, 5000.0);
  EXPECT_EQ(s.at("per_seed")[0].at("nonfinite_steps").get<int>(), 0);
  fs::remove_all(out.parent_path());
}

TEST(BnlBenchControl, BadInputIsOneLineExitTwoAndNoOutput) {
  const fs::path dir = MakeTempDir("control_bad");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--env", "CartPole-v1"}, "unknown env 'CartPole-v1'"},
      {{"--env", "HalfCheetah-v5"}, "expected one of MountainCarContinuous-v0, Pendulum-v1, "
                                    "SparsePendulum-v1, MoreSparsePendulum-v1, HalfCheetah-v4"},
      {{"--algo", "td3"}, "unknown algorithm 'td3'"},
      {{"--steps", "0"}, "--steps must be > 0"},
      {{"--seeds", "-1"}, "--seeds must be > 0"},
      {{"--eval-episodes", "0"}, "--eval-episodes must be > 0"},
  };
  for (const auto& [args, message] : cases) {
    const fs::path out = dir / "out";
    std::vector<std::string> argv = args;
    for (const auto& [option, value] : std::vector<std::pair<std::string, std::string>>{
             {"--steps", "50"}, {"--seeds", "1"}, {"--out", out.string()}}) {
      if (args[0] != option) argv.insert(argv.end(), {option, value});
    }
    const ProcessResult r = Control(argv);
    EXPECT_EQ(r.exit_code, 2) << message << ":\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(out)) << message;
  }
  // A value CLI11 cannot parse: its error line plus its "Run with --help" hint.
  const ProcessResult r = Control({"--steps", "many", "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--steps"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
