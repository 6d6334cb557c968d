// `bnl-bench bandit` output as a user meets it (issue 10): per-seed regret next to the mean, its
// own regret plot (skipped with a logged note, never a failure, when matplotlib is missing), and
// plot scripts that fail with one clear line on a missing or empty folder or without matplotlib.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "process_runner.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

const std::string kBench = std::string(BNL_BINARY_DIR) + "/bin/bnl-bench";
const std::string kDataset = std::string(BNL_SOURCE_DIR) + "/data/mushroom/agaricus-lepiota.data";
const std::string kTools = std::string(BNL_SOURCE_DIR) + "/tools/";
const std::string kPython = "/usr/bin/python3";

std::vector<std::vector<std::string>> Csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(ReadFile(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream cell_in(line);
    for (std::string cell; std::getline(cell_in, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::vector<std::string> BanditArgs(const std::string& out) {
  return {kBench,      "bandit", "--algo",        "greedy", "--steps",    "60",
          "--seeds",   "3",      "--seed-offset", "5",      "--threads",  "2",
          "--dataset", kDataset, "--out",         out,      "--progress", "off"};
}

TEST(BnlBenchPlot, BanditWritesPerSeedRegretWhoseMeanIsTheRegretCurve) {
  const std::string out = MakeTempDir("bandit-seeds") + "/run";
  const ProcessResult r = RunProcess(BanditArgs(out), seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto per_seed = Csv(out + "/regret_per_seed.csv");
  const auto mean = Csv(out + "/regret.csv");
  ASSERT_EQ(per_seed.size(), 61u);
  ASSERT_EQ(mean.size(), 61u);
  EXPECT_EQ(per_seed[0],
            (std::vector<std::string>{"step", "seed_5", "realised_seed_5", "seed_6",
                                      "realised_seed_6", "seed_7", "realised_seed_7"}));
  for (std::size_t t = 1; t < per_seed.size(); ++t) {
    ASSERT_EQ(per_seed[t].size(), 7u);
    EXPECT_EQ(per_seed[t][0], mean[t][0]);
    const double pseudo =
        (std::stod(per_seed[t][1]) + std::stod(per_seed[t][3]) + std::stod(per_seed[t][5])) / 3.0;
    const double realised =
        (std::stod(per_seed[t][2]) + std::stod(per_seed[t][4]) + std::stod(per_seed[t][6])) / 3.0;
    EXPECT_NEAR(pseudo, std::stod(mean[t][1]), 1e-6 * (1.0 + std::abs(pseudo))) << "step " << t;
    EXPECT_NEAR(realised, std::stod(mean[t][3]), 1e-6 * (1.0 + std::abs(realised))) << "step " << t;
  }
  // Its own plot (python3-matplotlib is a dependency, tools/install_deps.sh).
  EXPECT_GT(fs::file_size(out + "/plots/regret.png"), 1000u);
  // plot_bandit.py on the single run folder draws that run again.
  fs::remove(out + "/plots/regret.png");
  const ProcessResult plot = RunProcess({kPython, kTools + "plot_bandit.py", out}, seconds(60));
  EXPECT_EQ(plot.exit_code, 0) << plot.output;
  EXPECT_GT(fs::file_size(out + "/plots/regret.png"), 1000u);
  fs::remove_all(fs::path(out).parent_path());
}

TEST(BnlBenchPlot, WithoutMatplotlibTheRunSucceedsAndLogsThatThePlotWasSkipped) {
  const std::string dir = MakeTempDir("bandit-noplot");
  // A matplotlib that cannot be imported, found first on PYTHONPATH.
  fs::create_directories(dir + "/fake/matplotlib");
  std::ofstream(dir + "/fake/matplotlib/__init__.py")
      << "raise ImportError('no matplotlib here')\n";
  std::vector<std::string> argv = {"/usr/bin/env", "PYTHONPATH=" + dir + "/fake"};
  for (const std::string& a : BanditArgs(dir + "/run")) argv.push_back(a);
  const ProcessResult r = RunProcess(argv, seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no plot (matplotlib is not importable"), std::string::npos) << r.output;
  EXPECT_NE(ReadFile(dir + "/run/plot.log").find("plot skipped: matplotlib"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/run/plots/regret.png"));
  EXPECT_TRUE(fs::exists(dir + "/run/summary.json"));
  fs::remove_all(dir);
}

TEST(BnlBenchPlot, PlotScriptsFailWithOneLineOnNoInputOrNoMatplotlib) {
  const std::string dir = MakeTempDir("plot-scripts");
  fs::create_directories(dir + "/empty");
  for (const char* script : {"plot_bandit.py", "plot_mdp.py", "plot_formation.py"}) {
    struct Case {
      std::vector<std::string> argv;
      std::string message;
    };
    const std::vector<Case> cases = {
        {{kPython, kTools + script, dir + "/missing"}, "missing"},
        {{kPython, kTools + script, dir + "/empty"}, dir + "/empty"},
        // -S: without site-packages, so matplotlib is not importable.
        {{kPython, "-S", kTools + script, dir + "/empty"}, "matplotlib is missing"},
    };
    for (const Case& c : cases) {
      const ProcessResult r = RunProcess(c.argv, seconds(60));
      EXPECT_NE(r.exit_code, 0) << script << " " << c.argv.back() << ": " << r.output;
      EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1)
          << script << " " << c.argv.back() << ": " << r.output;
      EXPECT_NE(r.output.find(c.message), std::string::npos) << script << ": " << r.output;
      EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << script << ": " << r.output;
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
