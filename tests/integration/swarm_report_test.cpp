// The end of a run as a user meets it (issue 10): `swarm run` ends with the summary table, says
// plainly when consensus alone collided every episode, and `swarm report RUN_DIR` prints the same
// table later; metrics.json carries the run's provenance, its config hash checked here against
// the config.yaml on disk.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/version.hpp"
#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

const std::string kSide = std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_side.yaml";

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// FNV-1a 64 (offset basis 0xcbf29ce484222325, prime 0x100000001b3) as 16 hex digits.
std::string Fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

TEST(SwarmReport, ConsensusRunEndsWithTheTableAndTheAvoidanceNoteAndReportRepeatsIt) {
  const std::string out = MakeTempDir("report") + "/run";
  const ProcessResult r = RunProcess({kSwarm, "run", kSide, "--out", out, "--episodes", "3",
                                      "--seed", "11", "--transport", "inproc", "--progress", "off"},
                                     seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(
      Has(r.output, "3 episodes of formation_side, policy consensus, seed 11, over inproc\n"))
      << r.output;
  EXPECT_TRUE(Has(r.output, "  success            0.0 %  (0 of 3)\n")) << r.output;
  EXPECT_TRUE(Has(r.output, "  collision        100.0 %  (3 of 3)\n")) << r.output;
  EXPECT_TRUE(Has(r.output, "  timeout            0.0 %  (0 of 3)\n")) << r.output;
  EXPECT_TRUE(Has(r.output, "  ticks/s          ")) << r.output;
  EXPECT_TRUE(Has(r.output, "consensus policy (Eq. 13)")) << r.output;
  EXPECT_TRUE(Has(r.output, "--checkpoint models/bnl_ids_formation.ckpt")) << r.output;
  EXPECT_FALSE(Has(r.output, "restarts")) << r.output;

  // The same table from the folder (everything the run printed before its last line).
  const ProcessResult report = RunProcess({kSwarm, "report", out}, seconds(20));
  ASSERT_EQ(report.exit_code, 0) << report.output;
  const std::size_t last_line = r.output.rfind("swarm: ");
  ASSERT_NE(last_line, std::string::npos) << r.output;
  EXPECT_EQ(report.output, r.output.substr(0, last_line));

  const nlohmann::json m = ReadJson(out + "/metrics.json");
  const nlohmann::json& p = m["provenance"];
  EXPECT_EQ(p["scenario"], "formation_side");
  EXPECT_EQ(p["policy"], "consensus");
  EXPECT_EQ(p["seed"], 11u);
  EXPECT_EQ(p["episodes"], 3);
  EXPECT_EQ(p["transport"], "inproc");
  EXPECT_EQ(p["version"], cli::kProjectVersion);
  if (std::string(cli::kGitDescribe).empty()) {
    EXPECT_TRUE(p["git_describe"].is_null());
  } else {
    EXPECT_EQ(p["git_describe"], cli::kGitDescribe);
  }
  EXPECT_EQ(p["config_fnv1a64"], Fnv1a64(ReadFile(out + "/config.yaml")));
  fs::remove_all(fs::path(out).parent_path());
}

TEST(SwarmReport, AFolderWithoutAFinishedRunIsRefusedWithOneLine) {
  const std::string dir = MakeTempDir("report-empty");
  for (const std::string& folder : {dir, dir + "/missing"}) {
    const ProcessResult r = RunProcess({kSwarm, "report", folder}, seconds(20));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_TRUE(Has(r.output, "swarm report: '" + folder + "'")) << r.output;
  }
  EXPECT_TRUE(
      Has(RunProcess({kSwarm, "report", dir}, seconds(20)).output, "not a finished run folder"));
  fs::remove_all(dir);
}

// Issue 22: `swarm report A B ...` prints one table of several run folders (the demo's table),
// in text, md, csv or json, and names a folder that holds no finished run.
TEST(SwarmReport, SeveralFoldersMakeOneComparisonTableInEveryFormat) {
  const std::string dir = MakeTempDir("report-compare");
  for (const std::string policy : {"consensus", "orca"}) {
    const ProcessResult r =
        RunProcess({kSwarm, "run", kSide, "--out", dir + "/" + policy, "--policy", policy,
                    "--episodes", "2", "--seed", "5", "--transport", "inproc", "--progress", "off"},
                   seconds(120));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::string a = dir + "/consensus";
  const std::string b = dir + "/orca";
  const ProcessResult text = RunProcess({kSwarm, "report", a, b}, seconds(20));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_EQ(std::count(text.output.begin(), text.output.end(), '\n'), 3) << text.output;
  EXPECT_EQ(text.output.rfind("run ", 0), 0u) << text.output;
  EXPECT_TRUE(Has(text.output, a + "  consensus")) << text.output;
  EXPECT_TRUE(Has(text.output, "100.0%")) << text.output;  // consensus collides every episode

  const ProcessResult csv = RunProcess({kSwarm, "report", a, b, "--format", "csv"}, seconds(20));
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  EXPECT_TRUE(Has(csv.output, "\n" + a + ",consensus,2,0.0,1.0,0.0,,")) << csv.output;
  const nlohmann::json m = ReadJson(b + "/metrics.json");
  const ProcessResult json = RunProcess({kSwarm, "report", a, b, "--format", "json"}, seconds(20));
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const nlohmann::json rows = nlohmann::json::parse(json.output);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1]["run"], b);
  EXPECT_EQ(rows[1]["policy"], "orca");
  EXPECT_EQ(rows[1]["success_rate"], m["success_rate"]);
  EXPECT_EQ(rows[1]["min_separation_m"], m["min_separation_m"]);
  const ProcessResult md = RunProcess({kSwarm, "report", a, "--format", "md"}, seconds(20));
  ASSERT_EQ(md.exit_code, 0) << md.output;
  EXPECT_TRUE(Has(md.output, "| " + a + " | consensus | 2 | 0.0% | 100.0% |")) << md.output;

  const ProcessResult bad = RunProcess({kSwarm, "report", a, dir}, seconds(20));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_TRUE(Has(bad.output, "swarm report: '" + dir + "' is not a finished run folder"))
      << bad.output;
  const ProcessResult help = RunProcess({kSwarm, "report", "--help"}, seconds(20));
  EXPECT_EQ(help.exit_code, 0) << help.output;
  EXPECT_TRUE(Has(help.output, "--format text | md | csv | json")) << help.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
