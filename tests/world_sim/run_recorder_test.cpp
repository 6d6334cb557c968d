#include "world_sim/run_recorder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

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

TEST(RunRecorderTest, WritesHeaderRowsAndEpisodes) {
  const core::config::ScenarioConfig sc = Scenario();
  World w(sc, 1);
  RunRecorder rec(sc);
  for (int e = 0; e < 2; ++e) {
    w.ResetEpisode(e);
    rec.Record(w.Snapshot());
    while (!w.EpisodeDone()) {
      std::vector<cf::Command> c{{0, w.Snapshot().tick, 0.1, 0.0, -1, 0},
                                 {1, w.Snapshot().tick, 0.1, 0.0, -1, 0}};
      w.Step(c);
      rec.Record(w.Snapshot());
    }
  }
  ASSERT_EQ(rec.Episodes().size(), 2u);
  EXPECT_EQ(rec.Episodes()[1].episode, 1);
  EXPECT_EQ(rec.Metrics().episodes, 2);
  const std::filesystem::path dir = std::filesystem::path(BNL_BINARY_DIR) / "test_run_recorder";
  std::filesystem::create_directories(dir);
  rec.WriteTrajectoriesCsv(dir / "trajectories.csv");
  rec.WriteEpisodesCsv(dir / "episodes.csv");
  const std::string traj = Slurp(dir / "trajectories.csv");
  EXPECT_EQ(traj.rfind("episode,tick,robot_id,kind,x,y,vx,vy,heading\n", 0), 0u);
  const int ticks = rec.Episodes()[0].ticks + rec.Episodes()[1].ticks + 2;
  EXPECT_EQ(std::count(traj.begin(), traj.end(), '\n'), 1 + 3 * ticks);
  const std::string eps = Slurp(dir / "episodes.csv");
  EXPECT_EQ(eps.rfind(std::string(kEpisodesHeader) + "\n", 0), 0u);
  EXPECT_EQ(std::count(eps.begin(), eps.end(), '\n'), 3);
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

}  // namespace
}  // namespace swarm::world_sim
