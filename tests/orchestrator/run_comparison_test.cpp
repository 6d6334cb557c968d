// `swarm report A B ...` (orchestrator/run_comparison.hpp): one table of several run folders in
// each format, from metrics.json objects made here, and the refusal of a folder without a run.
#include "orchestrator/run_comparison.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "orchestrator/run_summary.hpp"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;

// A metrics.json object; ttg_s < 0: no successful episode (null), one_body: min separation null.
nlohmann::json Metrics(const std::string& policy, int episodes, int success, int collision,
                       double ttg_s, double error_m, double clearance_m) {
  const double n = episodes;
  return {{"episodes", episodes},
          {"success_rate", success / n},
          {"collision_rate", collision / n},
          {"timeout_rate", (episodes - success - collision) / n},
          {"mean_time_to_goal_s", ttg_s < 0 ? nlohmann::json() : nlohmann::json(ttg_s)},
          {"mean_formation_error_m", error_m},
          {"min_separation_m",
           std::isnan(clearance_m) ? nlohmann::json() : nlohmann::json(clearance_m)},
          {"ticks", 100},
          {"held_commands", 0},
          {"mean_return", -1.0},
          {"policy", policy},
          {"provenance", {{"policy", policy}, {"seed", 1001}}}};
}

std::vector<ComparedRun> TwoRuns() {
  return {{"runs/demo/consensus", Metrics("consensus", 4, 0, 4, -1.0, 0.5, -0.25)},
          {"trained_bnl-ids", Metrics("bnl-ids", 4, 3, 0, 31.25, 0.0371, 0.125)}};
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> Words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

TEST(RunComparison, TextIsOneAlignedRowPerRunWithTheDemosUnits) {
  const std::vector<std::string> lines = Lines(FormatRunComparison(TwoRuns(), TableFormat::kText));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("run                  policy     episodes  success  collision", 0), 0u)
      << lines[0];
  EXPECT_EQ(Words(lines[1]),
            (std::vector<std::string>{"runs/demo/consensus", "consensus", "4", "0.0%", "100.0%",
                                      "0.0%", "-", "0.500m", "-0.250m"}));
  EXPECT_EQ(Words(lines[2]),
            (std::vector<std::string>{"trained_bnl-ids", "bnl-ids", "4", "75.0%", "0.0%", "25.0%",
                                      "31.2s", "0.037m", "0.125m"}));
  // Names start in the same column, numbers end in the same column, in every row.
  EXPECT_EQ(lines[0].find(" policy"), lines[1].find(" consensus"));
  EXPECT_EQ(lines[1].find(" consensus"), lines[2].find(" bnl-ids"));
  EXPECT_EQ(lines[0].size(), lines[1].size());
  EXPECT_EQ(lines[1].size(), lines[2].size());
  EXPECT_EQ(lines[0].find("success") + 7, lines[2].find("75.0%") + 5);
}

TEST(RunComparison, MarkdownIsAGithubTableWithRightAlignedNumbers) {
  const std::vector<std::string> lines =
      Lines(FormatRunComparison(TwoRuns(), TableFormat::kMarkdown));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0],
            "| run | policy | episodes | success | collision | timeout | time to goal | "
            "formation err. | min clearance |");
  EXPECT_EQ(lines[1], "|---|---|---:|---:|---:|---:|---:|---:|---:|");
  EXPECT_EQ(lines[3],
            "| trained_bnl-ids | bnl-ids | 4 | 75.0% | 0.0% | 25.0% | 31.2s | 0.037m | 0.125m |");
}

TEST(RunComparison, CsvAndJsonCarryTheMetricsJsonNumbersAndNulls) {
  const std::vector<std::string> csv = Lines(FormatRunComparison(TwoRuns(), TableFormat::kCsv));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0],
            "run,policy,episodes,success_rate,collision_rate,timeout_rate,mean_time_to_goal_s,"
            "mean_formation_error_m,min_separation_m");
  EXPECT_EQ(csv[1], "runs/demo/consensus,consensus,4,0.0,1.0,0.0,,0.5,-0.25");
  EXPECT_EQ(csv[2], "trained_bnl-ids,bnl-ids,4,0.75,0.0,0.25,31.25,0.0371,0.125");

  const nlohmann::json j =
      nlohmann::json::parse(FormatRunComparison(TwoRuns(), TableFormat::kJson));
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["run"], "runs/demo/consensus");
  EXPECT_TRUE(j[0]["mean_time_to_goal_s"].is_null());
  EXPECT_EQ(j[1]["success_rate"], 0.75);
  EXPECT_EQ(j[1]["min_separation_m"], 0.125);
}

TEST(RunComparison, AOneBodyRunHasNoClearanceAndALabelWithACommaIsQuotedInCsv) {
  const std::vector<ComparedRun> runs = {
      {"a,b", Metrics("orca", 2, 2, 0, 10.0, 0.0, std::nan(""))}};
  EXPECT_EQ(Lines(FormatRunComparison(runs, TableFormat::kCsv))[1],
            "\"a,b\",orca,2,1.0,0.0,0.0,10.0,0.0,");
  EXPECT_EQ(Words(Lines(FormatRunComparison(runs, TableFormat::kText))[1]).back(), "-");
}

TEST(RunComparison, FormatNamesAreTheOnesTheCommandLineOffers) {
  EXPECT_EQ(TableFormatFromName("text"), TableFormat::kText);
  EXPECT_EQ(TableFormatFromName("md"), TableFormat::kMarkdown);
  EXPECT_EQ(TableFormatFromName("csv"), TableFormat::kCsv);
  EXPECT_EQ(TableFormatFromName("json"), TableFormat::kJson);
  EXPECT_EQ(TableFormatFromName("html"), std::nullopt);
}

TEST(RunComparison, AFolderWithoutAFinishedRunIsNamed) {
  const fs::path dir =
      fs::temp_directory_path() / ("bnl_run_comparison_" + std::to_string(getpid()));
  fs::create_directories(dir / "run");
  std::ofstream(dir / "run" / "metrics.json") << Metrics("orca", 2, 1, 0, 5.0, 0.1, 0.2).dump();
  fs::create_directories(dir / "empty");
  EXPECT_EQ(ReadComparedRuns({dir / "run"}).front().label, (dir / "run").string());
  EXPECT_EQ(ReadComparedRuns({(dir / "run").string() + "/"}).front().label, (dir / "run").string());
  try {
    ReadComparedRuns({dir / "run", dir / "empty"});
    ADD_FAILURE() << "no NotAFinishedRun";
  } catch (const NotAFinishedRun& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "empty").string()), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::orchestrator
