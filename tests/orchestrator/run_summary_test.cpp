// The end-of-run summary (orchestrator/run_summary.hpp), the provenance hash and the
// `validate --explain` output (orchestrator/config_explain.hpp).
#include "orchestrator/run_summary.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "idl/files/config_loader.hpp"
#include "orchestrator/config_explain.hpp"
#include "orchestrator/provenance.hpp"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;

nlohmann::json Metrics(int episodes, int success, int collision, const std::string& policy) {
  const double n = episodes;
  return {
      {"episodes", episodes},
      {"success_rate", success / n},
      {"collision_rate", collision / n},
      {"timeout_rate", (episodes - success - collision) / n},
      {"mean_time_to_goal_s", success > 0 ? nlohmann::json(31.25) : nlohmann::json()},
      {"mean_formation_error_m", 0.0371},
      {"min_separation_m", -0.05},
      {"ticks", 1234},
      {"held_commands", 0},
      {"mean_return", -1.5},
      {"ticks_per_second", 1291.6},
      {"policy", policy},
      {"transport", "dds"},
      {"restarts", 0},
      {"interrupted", false},
      {"provenance",
       {{"scenario", "formation_side"}, {"policy", policy}, {"seed", 7}, {"transport", "dds"}}}};
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(RunSummary, RatesArePercentagesWithCounts) {
  const std::string s = FormatRunSummary(Metrics(20, 9, 10, "orca"));
  EXPECT_TRUE(Has(s, "20 episodes of formation_side, policy orca, seed 7, over dds")) << s;
  EXPECT_TRUE(Has(s, "success           45.0 %  (9 of 20)")) << s;
  EXPECT_TRUE(Has(s, "collision         50.0 %  (10 of 20)")) << s;
  EXPECT_TRUE(Has(s, "timeout            5.0 %  (1 of 20)")) << s;
  EXPECT_TRUE(Has(s, "time to goal     31.25 s")) << s;
  EXPECT_TRUE(Has(s, "formation error  0.037 m")) << s;
  EXPECT_TRUE(Has(s, "min separation   -0.050 m")) << s;
  EXPECT_TRUE(Has(s, "ticks/s          1292")) << s;
  // Zero counters are left out; the consensus note is for consensus only.
  EXPECT_FALSE(Has(s, "restarts")) << s;
  EXPECT_FALSE(Has(s, "held commands")) << s;
  EXPECT_FALSE(Has(s, "dropped samples")) << s;
  EXPECT_FALSE(Has(s, "note:")) << s;
}

TEST(RunSummary, NonZeroCountersAreShown) {
  nlohmann::json m = Metrics(4, 4, 0, "scripted");
  m["restarts"] = 3;
  m["world_restarts"] = 1;
  m["agent_restarts"] = 2;
  m["dds"] = {{"held_commands", 5u}, {"dropped_samples", 2u}};
  m["learner"] = {{"dropped_samples", 1u}};
  const std::string s = FormatRunSummary(m);
  EXPECT_TRUE(Has(s, "restarts         3 (world 1, agents 2, learner 0)")) << s;
  EXPECT_TRUE(Has(s, "held commands    5")) << s;
  EXPECT_TRUE(Has(s, "dropped samples  3")) << s;
}

// A failed run's table says that it covers the finished episodes only; metrics.json has the
// reason (`failure`, null when the run did not fail).
TEST(RunSummary, AFailedRunSaysItsFiguresCoverTheFinishedEpisodes) {
  nlohmann::json m = Metrics(20, 9, 10, "orca");
  m["failure"] = nullptr;
  EXPECT_FALSE(Has(FormatRunSummary(m), "failed")) << FormatRunSummary(m);
  m["failure"] = "world could not write its results";
  const std::string s = FormatRunSummary(m);
  EXPECT_TRUE(Has(s, "failed: the figures cover the 20 finished episodes")) << s;
}

TEST(RunSummary, EveryConsensusEpisodeCollidingNamesThePoliciesThatAvoid) {
  const std::string s = FormatRunSummary(Metrics(3, 0, 3, "consensus"));
  EXPECT_TRUE(Has(s, "time to goal     -")) << s;
  EXPECT_TRUE(Has(s, "consensus policy (Eq. 13)")) << s;
  EXPECT_TRUE(Has(s, "does not avoid obstacles")) << s;
  for (const char* policy : {"--policy scripted", "--policy orca", "swarm eval",
                             "--checkpoint models/bnl_ids_formation.ckpt"}) {
    EXPECT_TRUE(Has(s, policy)) << policy << " not in " << s;
  }
  // One episode that does not collide: no note.
  EXPECT_FALSE(Has(FormatRunSummary(Metrics(3, 1, 2, "consensus")), "note:"));
}

TEST(RunSummary, ReportRefusesAFolderWithoutAFinishedRun) {
  const fs::path dir = fs::temp_directory_path() / ("bnl-summary-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  EXPECT_THROW(ReadFinishedRunMetrics(dir), NotAFinishedRun);
  EXPECT_THROW(ReadFinishedRunMetrics(dir / "missing"), NotAFinishedRun);
  std::ofstream(dir / "metrics.json") << "{\"episodes\": 3}";
  EXPECT_THROW(ReadFinishedRunMetrics(dir), NotAFinishedRun);
  std::ofstream(dir / "metrics.json") << Metrics(3, 1, 2, "orca").dump();
  EXPECT_EQ(ReadFinishedRunMetrics(dir)["episodes"], 3);
  fs::remove_all(dir);
}

TEST(Provenance, Fnv1a64MatchesTheReferenceVectors) {
  // Test vectors of the FNV reference (Fowler, Noll, Vo): "", "a", "foobar".
  EXPECT_EQ(Fnv1a64Hex(""), "cbf29ce484222325");
  EXPECT_EQ(Fnv1a64Hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(Fnv1a64Hex("foobar"), "85944171f73967e8");
}

constexpr const char* kConfig = R"(scenario:
  name: tiny
  formations:
    - start_m: [0, 0]
      goal_m: [2, 0]
      topology: ring
      robots:
        - {offset_m: [0, 0.5]}
        - {offset_m: [0, -0.5]}
        - {offset_m: [0.5, 0]}
run:
  episodes: 4
)";

TEST(ConfigExplain, MarksExactlyTheFieldsTheFileLeavesOut) {
  const core::config::RunConfig config = runfiles::ParseRunConfig(kConfig, "tiny.yaml");
  const std::string text = ExplainConfig(config, kConfig);
  EXPECT_TRUE(Has(text, "name: \"tiny\"\n")) << text;
  EXPECT_TRUE(Has(text, "episodes: 4\n")) << text;
  EXPECT_TRUE(Has(text, "topology: ring\n")) << text;
  EXPECT_TRUE(Has(text, "dt_s: 0.2  # default\n")) << text;
  EXPECT_TRUE(Has(text, "seed: 1  # default\n")) << text;
  EXPECT_TRUE(Has(text, "goal: 1  # default\n")) << text;  // the whole reward section
  EXPECT_TRUE(Has(text,
                  "# summary: 3 robots in 1 formation (ring graph), 0 obstacles, "
                  "0 static boxes; 4 episodes of policy consensus, seed 1\n"))
      << text;
  // The output is the resolved config: read back, it is the same config.
  EXPECT_EQ(runfiles::DumpRunConfig(runfiles::ParseRunConfig(text, "explained")),
            runfiles::DumpRunConfig(config));
}

}  // namespace
}  // namespace swarm::orchestrator
