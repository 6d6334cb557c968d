// replay.html from a run folder (orchestrator/replay_page.hpp): the embedded data is exactly the
// run's files, the episode cap is said on the page, nothing in the data can end its script block,
// and bad folders are refused with one line naming the file.
#include "orchestrator/replay_page.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "idl/files/config_loader.hpp"
#include "orchestrator/inproc_runner.hpp"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A finished 3-episode consensus run of formation_opposite (with obstacles), in process.
fs::path MakeRun(const std::string& name, const std::string& scenario_name = "") {
  const fs::path dir = fs::path(BNL_BINARY_DIR) / "test_replay_page" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  core::config::RunConfig c = runfiles::LoadRunConfig(fs::path(BNL_SOURCE_DIR) /
                                                      "configs/scenarios/formation_opposite.yaml");
  c.run.episodes = 3;
  c.scenario.max_steps = 60;
  if (!scenario_name.empty()) c.scenario.name = scenario_name;
  std::ofstream(dir / "config.yaml") << runfiles::DumpRunConfig(c);
  RunInproc(c, dir);
  return dir;
}

// The JSON of the page's data block.
nlohmann::json PageData(const std::string& page) {
  const std::string open = "<script id=\"replay-data\" type=\"application/json\">";
  const std::size_t from = page.find(open);
  EXPECT_NE(from, std::string::npos);
  const std::size_t start = from + open.size();
  const std::size_t end = page.find("</script>", start);
  return nlohmann::json::parse(page.substr(start, end - start));
}

TEST(ReplayPageTest, EmbedsTheRunsFilesExactlyAndSaysWhatItShows) {
  const fs::path dir = MakeRun("exact");
  const ReplayPageSummary summary = WriteReplayPage(dir, 2);
  EXPECT_EQ(summary.shown, 2);
  EXPECT_EQ(summary.total, 3);
  EXPECT_EQ(summary.path, dir / "replay.html");
  const std::string page = Slurp(dir / "replay.html");
  EXPECT_EQ(page.find("__REPLAY_DATA__"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "replay.html.tmp"));
  // Self-contained: nothing is fetched from anywhere.
  for (const char* remote : {"http://", "https://", "src=", "@import"}) {
    EXPECT_EQ(page.find(remote), std::string::npos) << remote;
  }
  const nlohmann::json data = PageData(page);
  EXPECT_EQ(data["run"]["episodes_shown"], 2);
  EXPECT_EQ(data["run"]["episodes_total"], 3);
  EXPECT_EQ(data["run"]["policy"], "consensus");
  EXPECT_EQ(data["run"]["transport"], "unknown");  // no metrics.json in this folder
  EXPECT_EQ(data["run"]["decisions"], false);
  EXPECT_EQ(data["run"]["robots"].size(), 4u);
  EXPECT_FALSE(data["run"]["edges"].empty());
  ASSERT_EQ(data["episodes"].size(), 2u);

  // Every trajectories.csv row of the shown episodes is in the frames, as the same double.
  std::istringstream rows(Slurp(dir / "trajectories.csv"));
  std::string line;
  std::getline(rows, line);
  int checked = 0;
  while (std::getline(rows, line)) {
    std::vector<std::string> c;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
    const int episode = std::stoi(c[0]);
    if (episode >= 2) break;
    const nlohmann::json& e = data["episodes"][episode];
    const std::size_t bodies = e["kinds"].size();
    const std::size_t at = (std::stoul(c[1]) * bodies + std::stoul(c[2])) * 3;
    EXPECT_EQ(e["frames"][at].get<double>(), std::strtod(c[4].c_str(), nullptr)) << line;
    EXPECT_EQ(e["frames"][at + 1].get<double>(), std::strtod(c[5].c_str(), nullptr)) << line;
    EXPECT_EQ(e["frames"][at + 2].get<double>(), std::strtod(c[8].c_str(), nullptr)) << line;
    EXPECT_EQ(e["kinds"][std::stoul(c[2])], c[3] == "robot" ? 0 : 1);
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(data["episodes"][0]["frames"].size() +
                                      data["episodes"][1]["frames"].size()) /
                         3);
  // The outcome comes from episodes.csv.
  std::istringstream episodes(Slurp(dir / "episodes.csv"));
  std::getline(episodes, line);
  std::getline(episodes, line);
  EXPECT_EQ(line.rfind("0," + data["episodes"][0]["end"].get<std::string>() + ",", 0), 0u) << line;

  // Asking for more than there are shows all.
  EXPECT_EQ(WriteReplayPage(dir, 50).shown, 3);
}

TEST(ReplayPageTest, DataCannotCloseItsScriptBlock) {
  const fs::path dir = MakeRun("script", "evil</script><script>alert(1)</script>");
  WriteReplayPage(dir, 1);
  const std::string page = Slurp(dir / "replay.html");
  EXPECT_EQ(page.find("alert(1)</script>"), std::string::npos);
  EXPECT_EQ(PageData(page)["run"]["scenario"], "evil</script><script>alert(1)</script>");
}

TEST(ReplayPageTest, RefusesBadFoldersWithOneLine) {
  const fs::path missing = fs::path(BNL_BINARY_DIR) / "test_replay_page" / "no_such_run";
  fs::remove_all(missing);
  try {
    WriteReplayPage(missing, 3);
    FAIL() << "no error";
  } catch (const ReplayInputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_run"), std::string::npos) << e.what();
  }
  EXPECT_THROW(WriteReplayPage(missing, 0), ReplayInputError);

  // A trajectories.csv cut short: the episode that lost rows is named.
  const fs::path dir = MakeRun("cut");
  std::string traj = Slurp(dir / "trajectories.csv");
  traj.erase(traj.rfind('\n', traj.size() - 2) + 1);  // drop the last row
  std::ofstream(dir / "trajectories.csv", std::ios::binary | std::ios::trunc) << traj;
  try {
    WriteReplayPage(dir, 3);
    FAIL() << "no error";
  } catch (const ReplayInputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("trajectories.csv: episode 2 has"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir / "replay.html"));
  fs::remove(dir / "episodes.csv");
  EXPECT_THROW(WriteReplayPage(dir, 3), ReplayInputError);
}

}  // namespace
}  // namespace swarm::orchestrator
