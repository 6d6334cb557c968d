// Watching a run (issue 10): every run folder gets replay.html and plots/trajectories.png;
// `swarm replay RUN_DIR --episodes N` rewrites the page; tools/plot_trajectories.py titles its
// figure and panels, says when it shows a subset, and fails with one line (non-zero) for a
// missing folder or a python without matplotlib.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

const std::string kPython = "/usr/bin/python3";
const std::string kPlot = std::string(BNL_SOURCE_DIR) + "/tools/plot_trajectories.py";
const std::string kOpposite =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_opposite.yaml";

int Lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Each test gets a finished 4-episode in-process run of the Fig. 7 opposite pattern.
class Watch : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = MakeTempDir("watch");
    const ProcessResult r = RunProcess({kSwarm, "run", kOpposite, "--out", RunDir(), "--transport",
                                        "inproc", "--episodes", "4", "--progress", "off"},
                                       seconds(120));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string RunDir() const { return root_ + "/run"; }

 private:
  std::string root_;
};

TEST_F(Watch, EveryRunFolderGetsAReplayPageAndAPlot) {
  EXPECT_TRUE(fs::exists(RunDir() + "/replay.html"));
  EXPECT_TRUE(fs::exists(RunDir() + "/plots/trajectories.png"))
      << ReadFile(RunDir() + "/logs/plot.log");
  EXPECT_NE(ReadFile(RunDir() + "/replay.html").find("\"episodes_shown\":4,\"episodes_total\":4"),
            std::string::npos);
}

TEST_F(Watch, ReplayRewritesThePageWithTheEpisodesAskedFor) {
  const ProcessResult r = RunProcess({kSwarm, "replay", RunDir(), "--episodes", "2"}, seconds(30));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("showing 2 of 4 episodes"), std::string::npos) << r.output;
  EXPECT_NE(ReadFile(RunDir() + "/replay.html").find("\"episodes_shown\":2,\"episodes_total\":4"),
            std::string::npos);

  const ProcessResult missing = RunProcess({kSwarm, "replay", "/nonexistent/run"}, seconds(30));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_EQ(Lines(missing.output), 1) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/run"), std::string::npos) << missing.output;

  const ProcessResult zero =
      RunProcess({kSwarm, "replay", RunDir(), "--episodes", "0"}, seconds(30));
  EXPECT_EQ(zero.exit_code, 2) << zero.output;
  EXPECT_EQ(Lines(zero.output), 1) << zero.output;
}

TEST_F(Watch, PlotTitlesTheFigureAndSaysWhichEpisodesItShows) {
  const std::string svg = RunDir() + "/plots/check.svg";
  const ProcessResult r =
      RunProcess({kPython, kPlot, RunDir(), "--episodes", "3", "--out", svg}, seconds(60));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string text = ReadFile(svg);
  // The figure title: scenario, policy, seed, transport, and the subset.
  for (const char* s : {"formation_opposite", "policy consensus", "seed ", "transport inproc",
                        "showing 3 of 4 episodes", "episode 0: ", "formation robot path",
                        "collision", "end of path", "arena wall"}) {
    EXPECT_NE(text.find(s), std::string::npos) << s;
  }
  EXPECT_EQ(text.find("episode 3: "), std::string::npos);  // not shown: it is the 4th

  const std::string png = RunDir() + "/plots/all.png";
  const ProcessResult all =
      RunProcess({kPython, kPlot, RunDir(), "--episodes", "4", "--out", png}, seconds(60));
  ASSERT_EQ(all.exit_code, 0) << all.output;
  EXPECT_EQ(ReadFile(png).substr(0, 8), "\x89PNG\r\n\x1a\n");
}

TEST_F(Watch, PlotFailsWithOneLineWithoutInputOrMatplotlib) {
  const ProcessResult missing = RunProcess({kPython, kPlot, "/nonexistent/run"}, seconds(30));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_EQ(Lines(missing.output), 1) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/run: no such run folder"), std::string::npos)
      << missing.output;

  const std::string empty = MakeTempDir("plot-empty");
  const ProcessResult no_csv = RunProcess({kPython, kPlot, empty}, seconds(30));
  EXPECT_EQ(no_csv.exit_code, 2) << no_csv.output;
  EXPECT_EQ(Lines(no_csv.output), 1) << no_csv.output;
  EXPECT_NE(no_csv.output.find("trajectories.csv"), std::string::npos) << no_csv.output;
  fs::remove_all(empty);

  // -S: no site packages, so no matplotlib.
  const ProcessResult bare = RunProcess({kPython, "-S", kPlot, RunDir()}, seconds(30));
  EXPECT_EQ(bare.exit_code, 1) << bare.output;
  EXPECT_EQ(Lines(bare.output), 1) << bare.output;
  EXPECT_NE(bare.output.find("matplotlib is not available"), std::string::npos) << bare.output;
}

}  // namespace
}  // namespace swarm::integration
