// exploration.csv of a swarm run (orchestrator/exploration_report.hpp): decisions.csv rows with
// a learned decision are summarised per interval of episodes (the share that left the greedy
// action, percentiles of zeta^2 = zeta squared, rho^2, b/(a-1) and the IDS ratio), rows without
// one are left out, a run without decisions.csv gets nothing, and a malformed file is refused.
#include "orchestrator/exploration_report.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "idl/files/file_write.hpp"
#include "world_sim/csv_rows.hpp"
#include "world_sim/run_recorder.hpp"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;

class ExplorationReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("exploration_report_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void WriteDecisions(const std::string& rows) {
    std::ofstream(dir_ / "decisions.csv") << world_sim::kDecisionsHeader << "\n" << rows;
  }
  std::vector<std::vector<std::string>> Rows() {
    std::vector<std::vector<std::string>> out;
    std::ifstream in(dir_ / "exploration.csv");
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) out.push_back(world_sim::SplitCsvLine(line));
    return out;
  }
  fs::path dir_;
};

TEST_F(ExplorationReportTest, SummarisesLearnedDecisionsPerIntervalOfEpisodes) {
  // Episodes 0-1 form the first interval of 2, episode 2 the second. The row of episode 0 with
  // an empty `explored` is no learned decision (no model yet) and is left out.
  WriteDecisions(
      "0,0,0,3,,,,,,\n"
      "0,1,0,3,1,1,0.25,0.5,2,\n"
      "0,1,1,4,2,0,0.5,0.5,3,\n"
      "1,0,0,3,3,0,0.75,0.5,4,\n"
      "1,0,1,3,4,1,1,0.5,5,\n"
      "2,0,0,1,0.5,0,,,,\n");
  ASSERT_TRUE(WriteExplorationReport("/nonexistent", dir_, 2));
  const std::vector<std::vector<std::string>> rows = Rows();
  ASSERT_EQ(rows.size(), 2u);
  // episode_from, episode_to, decisions, non_greedy_share, zeta2 p10/p50/p90, rho2 ..., ratio ...
  EXPECT_EQ(rows[0][0], "0");
  EXPECT_EQ(rows[0][1], "1");
  EXPECT_EQ(rows[0][2], "4");
  EXPECT_EQ(std::stod(rows[0][3]), 0.5);
  // zeta^2 = 1, 4, 9, 16: nearest ranks 0.1 * 3 + 0.5 -> 0, 0.5 * 3 + 0.5 -> 2, 0.9 * 3 + 0.5 -> 3.
  EXPECT_EQ(std::stod(rows[0][4]), 1.0);
  EXPECT_EQ(std::stod(rows[0][5]), 9.0);
  EXPECT_EQ(std::stod(rows[0][6]), 16.0);
  EXPECT_EQ(std::stod(rows[0][8]), 0.75);  // rho2 median
  EXPECT_EQ(std::stod(rows[0][11]), 0.5);  // b/(a-1) median
  EXPECT_EQ(std::stod(rows[0][14]), 4.0);  // ratio median
  // The second interval: one greedy decision without rho2, b/(a-1) or ratio (DQN-like).
  EXPECT_EQ(rows[1][0], "2");
  EXPECT_EQ(rows[1][2], "1");
  EXPECT_EQ(std::stod(rows[1][3]), 0.0);
  EXPECT_EQ(std::stod(rows[1][5]), 0.25);
  EXPECT_EQ(rows[1][8], "nan");
  EXPECT_EQ(rows[1][14], "nan");
}

TEST_F(ExplorationReportTest, NothingWithoutDecisionsAndAMalformedFileIsRefused) {
  EXPECT_FALSE(WriteExplorationReport("/nonexistent", dir_, 50));
  EXPECT_FALSE(fs::exists(dir_ / "exploration.csv"));
  WriteDecisions("0,0,0,3,1,1,0.25\n");  // 7 fields
  EXPECT_THROW(WriteExplorationReport("/nonexistent", dir_, 50), std::runtime_error);
  WriteDecisions("0,0,0,3,x,1,0.25,0.5,2\n");
  EXPECT_THROW(WriteExplorationReport("/nonexistent", dir_, 50), std::runtime_error);
  EXPECT_THROW(WriteExplorationReport("/nonexistent", dir_, 0), std::invalid_argument);
}

TEST_F(ExplorationReportTest, AnUnwritableReportNamesTheFileAndTheReason) {
  WriteDecisions("0,0,0,3,0.5,1,0.25,0.5,2,\n");
  fs::create_directories(dir_ / "exploration.csv");  // a folder where the file goes
  try {
    WriteExplorationReport("/nonexistent", dir_, 50);
    ADD_FAILURE() << "wrote over a folder";
  } catch (const runfiles::WriteError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot write " + (dir_ / "exploration.csv").string()), std::string::npos)
        << what;
    EXPECT_NE(what.find(std::strerror(EISDIR)), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir_ / "exploration.csv.tmp"));
}

}  // namespace
}  // namespace swarm::orchestrator
