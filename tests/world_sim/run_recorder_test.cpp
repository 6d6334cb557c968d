#include "world_sim/run_recorder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "idl/files/file_write.hpp"
#include "tests/file_size_limit.hpp"
#include "world_sim/result_files.hpp"
#include "world_sim/world.hpp"

namespace swarm::world_sim {
namespace {

namespace cf = core::formation;

core::config::ScenarioConfig Scenario() {
  core::config::ScenarioConfig s;
  s.max_steps = 5;
  core::config::FormationConfig f;
  f.goal_m = {3.0, 0.0};
  for (double y : {-0.3, 0.3}) f.robots.push_back({{0.0, y}, 0.1});
  s.formations.push_back(f);
  s.obstacles.pattern = core::config::ObstaclePattern::kOpposite;
  s.obstacles.count = 1;
  return s;
}

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RunRecorderTest, RowFormatIsExactAndRoundTrips) {
  cf::WorldSnapshot s;
  s.episode = 2;
  s.tick = 7;
  const cf::BodyState b{3, cf::BodyKind::kObstacle, {0.1, -2.5}, {1.0 / 3.0, 0.0}, -0.5, 0.1};
  EXPECT_EQ(TrajectoryRow(s, b), "2,7,3,obstacle,0.1,-2.5,0.3333333333333333,0,-0.5");
  EXPECT_EQ(std::stod("0.3333333333333333"), 1.0 / 3.0);
}

// Plays episode `e` of the world with both robots driving straight, recording every snapshot.
void PlayEpisode(World& w, RunRecorder& rec, int e) {
  w.ResetEpisode(e);
  rec.Record(w.Snapshot());
  while (!w.EpisodeDone()) {
    std::vector<cf::Command> c{{0, w.Snapshot().tick, 0.1, 0.0, -1, 0},
                               {1, w.Snapshot().tick, 0.1, 0.0, -1, 0}};
    w.Step(c);
    rec.Record(w.Snapshot());
  }
}

std::filesystem::path FreshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(BNL_BINARY_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "logs");
  return dir;
}

TEST(RunRecorderTest, StreamsEachEpisodeAsItEnds) {
  const core::config::ScenarioConfig sc = Scenario();
  World w(sc, 1);
  const std::filesystem::path dir = FreshDir("test_run_recorder");
  RunRecorder rec(sc, {dir / "trajectories.csv", dir / "episodes.csv", false});
  PlayEpisode(w, rec, 0);
  // Episode 0 is on disk before episode 1 starts (a crash now would keep it).
  const std::string eps0 = Slurp(dir / "episodes.csv");
  EXPECT_EQ(eps0, std::string(kEpisodesHeader) + "\n" + EpisodeRow(rec.LastEpisode()) + "\n");
  const int ticks0 = rec.LastEpisode().ticks;
  PlayEpisode(w, rec, 1);
  EXPECT_EQ(rec.EpisodesClosed(), 2);
  EXPECT_EQ(rec.LastEpisode().episode, 1);
  EXPECT_EQ(rec.Metrics().episodes, 2);
  const std::string traj = Slurp(dir / "trajectories.csv");
  EXPECT_EQ(traj.rfind("episode,tick,robot_id,kind,x,y,vx,vy,heading\n", 0), 0u);
  const int ticks = ticks0 + rec.LastEpisode().ticks + 2;
  EXPECT_EQ(std::count(traj.begin(), traj.end(), '\n'), 1 + 3 * ticks);
  const std::string eps = Slurp(dir / "episodes.csv");
  EXPECT_EQ(std::count(eps.begin(), eps.end(), '\n'), 3);
  EXPECT_EQ(ReadEpisodesCsv(dir / "episodes.csv").size(), 2u);
}

TEST(RunRecorderTest, AnUnfinishedEpisodeNeverReachesTheFiles) {
  const core::config::ScenarioConfig sc = Scenario();
  World w(sc, 1);
  const std::filesystem::path dir = FreshDir("test_run_recorder_cut");
  {
    RunRecorder rec(sc, {dir / "trajectories.csv", dir / "episodes.csv", false});
    PlayEpisode(w, rec, 0);
    w.ResetEpisode(1);
    rec.Record(w.Snapshot());  // episode 1 begins, then the process "dies" (recorder dropped)
  }
  EXPECT_EQ(ReadEpisodesCsv(dir / "episodes.csv").size(), 1u);
  const std::string traj = Slurp(dir / "trajectories.csv");
  EXPECT_EQ(traj.find("\n1,"), std::string::npos) << "rows of the cut episode were written";
}

TEST(ResultFilesTest, RecoveryContinuesAfterTheLastCommittedEpisode) {
  const core::config::ScenarioConfig sc = Scenario();
  World w(sc, 1);
  const std::filesystem::path dir = FreshDir("test_result_files");
  EXPECT_EQ(NextEpisodeOnDisk(dir, 3), 3);  // no episodes.csv yet
  {
    RunRecorder rec(sc, {dir / "trajectories.csv", dir / "episodes.csv", false});
    for (int e = 0; e < 3; ++e) PlayEpisode(w, rec, e);
  }
  const std::string full_traj = Slurp(dir / "trajectories.csv");
  EXPECT_EQ(NextEpisodeOnDisk(dir, 0), 3);
  EXPECT_EQ(NextEpisodeOnDisk(dir, 5), 5);
  // Recovery after a crash in episode 2: drop episode 2 everywhere, replay it appending.
  TruncateResults(dir, 2);
  EXPECT_EQ(NextEpisodeOnDisk(dir, 0), 2);
  EXPECT_EQ(Slurp(dir / "trajectories.csv").find("\n2,"), std::string::npos);
  {
    RunRecorder rec(sc, {dir / "trajectories.csv", dir / "episodes.csv", true});
    PlayEpisode(w, rec, 2);
  }
  EXPECT_EQ(Slurp(dir / "trajectories.csv"), full_traj);  // byte for byte the uninterrupted run
  EXPECT_EQ(ReadEpisodesCsv(dir / "episodes.csv").size(), 3u);
}

TEST(ResultFilesTest, AppenderStartsNewFilesWithTheHeaderAndExtendsOldOnes) {
  const std::filesystem::path dir = FreshDir("test_csv_appender");
  { CsvAppender a(dir / "t.csv", "h", true); a.Append("1\n"); }
  { CsvAppender a(dir / "t.csv", "h", true); a.Append("2\n"); }
  EXPECT_EQ(Slurp(dir / "t.csv"), "h\n1\n2\n");
  { CsvAppender a(dir / "t.csv", "h", false); a.Append("3\n"); }
  EXPECT_EQ(Slurp(dir / "t.csv"), "h\n3\n");
  EXPECT_THROW(CsvAppender(dir / "missing" / "t.csv", "h", false), std::runtime_error);
}

// The episode row commits an episode (result_files.hpp): when it cannot be written, the rows
// already written for that episode are cut out of trajectories.csv again, and the episode does
// not count. episodes.csv is made the larger file (earlier rows of a resumed run) so that a file
// size limit between the two lets the trajectory rows through and stops the episode row.
TEST(RunRecorderTest, AnEpisodeWhoseRowCannotBeWrittenLeavesNoRowsAnywhere) {
  const core::config::ScenarioConfig sc = Scenario();
  World w(sc, 1);
  const std::filesystem::path dir = FreshDir("test_recorder_commit_fails");
  std::ofstream(dir / "episodes.csv") << kEpisodesHeader << "\n"
                                      << std::string(64 * 1024, '#') << "\n";
  const std::string episodes_before = Slurp(dir / "episodes.csv");
  RunRecorder rec(sc, {dir / "trajectories.csv", dir / "episodes.csv", true});
  const std::string trajectories_before = Slurp(dir / "trajectories.csv");
  {
    // A 5-tick episode of 3 bodies is ~1.5 KB of trajectory rows: well under the limit.
    const test_support::FileSizeLimit limit(episodes_before.size() + 8);
    EXPECT_THROW(PlayEpisode(w, rec, 0), runfiles::WriteError);
  }
  EXPECT_EQ(Slurp(dir / "trajectories.csv"), trajectories_before);
  EXPECT_EQ(Slurp(dir / "episodes.csv"), episodes_before);
  EXPECT_EQ(rec.EpisodesClosed(), 0);
}

TEST(RunRecorderTest, RejectsGapsInTicks) {
  const core::config::ScenarioConfig sc = Scenario();
  World w(sc, 1);
  RunRecorder rec(sc);
  cf::WorldSnapshot s = w.Snapshot();
  rec.Record(s);
  s.tick = 2;
  EXPECT_THROW(rec.Record(s), std::invalid_argument);
}

// decisions.csv: one row per applied command with the action and zeta (empty when NaN),
// committed with the episode, cut on recovery like the other files.
TEST(RunRecorderTest, RecordsDecisionsWithTheirEpisode) {
  const core::config::ScenarioConfig sc = Scenario();
  World w(sc, 1);
  const std::filesystem::path dir = FreshDir("test_run_recorder_decisions");
  RecorderFiles files{dir / "trajectories.csv", dir / "episodes.csv", false};
  files.decisions = dir / "decisions.csv";
  int rows_episode0 = 0;
  {
    RunRecorder rec(sc, files);
    int rows = 0;
    for (int e = 0; e < 2; ++e) {
      w.ResetEpisode(e);
      rec.Record(w.Snapshot());
      while (!w.EpisodeDone()) {
        std::vector<cf::Command> c{{0, w.Snapshot().tick, 0.1, 0.0, 3, 0},
                                   {1, w.Snapshot().tick, 0.1, 0.0, 4, 0}};
        c[0].zeta = 0.25;  // c[1] keeps NaN: no learned decision
        c[0].explored = 1;
        c[0].rho2 = 0.5;
        c[0].ratio = 2.0;  // noise_variance stays NaN: empty
        rec.RecordCommands(c);
        w.Step(c);
        rec.Record(w.Snapshot());
      }
      // Rows reach the file only when the episode ends: one per robot per step.
      rows += 2 * rec.LastEpisode().ticks;
      if (e == 0) rows_episode0 = rows;
      const std::string text = Slurp(dir / "decisions.csv");
      EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + rows);
    }
    std::vector<cf::Command> stale{{0, 0, 0.1, 0.0, 3, 0}};
    w.ResetEpisode(2);
    rec.Record(w.Snapshot());
    w.Step(stale);
    rec.Record(w.Snapshot());
    EXPECT_THROW(rec.RecordCommands(stale), std::invalid_argument);  // tick 0 command at tick 1
  }
  const std::string text = Slurp(dir / "decisions.csv");
  EXPECT_EQ(
      text.rfind(std::string(kDecisionsHeader) + "\n0,0,0,3,0.25,1,0.5,,2,\n0,0,1,4,,,,,,\n", 0),
      0u);
  TruncateResults(dir, 1);
  const std::string cut = Slurp(dir / "decisions.csv");
  EXPECT_EQ(cut.find("\n1,"), std::string::npos);
  EXPECT_EQ(std::count(cut.begin(), cut.end(), '\n'), 1 + rows_episode0);
}

}  // namespace
}  // namespace swarm::world_sim
