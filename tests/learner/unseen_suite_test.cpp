// The held-out suite configs/scenarios/unseen/ (its README.md): at least 5 scenes, each outside
// the training distribution, and never named by the training script or any config it reads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/formation/scenario.hpp"
#include "idl/files/config_loader.hpp"

namespace swarm {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = BNL_SOURCE_DIR;

std::string Text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// What makes a scene unseen (README.md): outside the generator's ranges and the Fig. 7 configs.
std::vector<std::string> UnseenBecause(const core::config::ScenarioConfig& s) {
  std::vector<std::string> why;
  const core::config::ObstaclesConfig& o = s.obstacles;
  if (o.speed_mps * (1.0 - o.speed_jitter) > 0.7) why.push_back("faster than 0.7 m/s");
  if (o.count > 8) why.push_back("more than 8 obstacles");
  if (o.radius_m != 0.1) why.push_back("obstacle radius");
  if (s.formations.size() != 1) why.push_back("several formations");
  for (const core::config::FormationConfig& f : s.formations) {
    const Eigen::Vector2d route = f.goal_m - f.start_m;
    if (f.start_m != Eigen::Vector2d(-3.5, 0.0) || route.y() != 0.0 || route.x() <= 0.0) {
      why.push_back("another route");
    }
  }
  if (o.start_delay_s > 0.0 && o.pattern != core::config::ObstaclePattern::kSpread) {
    why.push_back("a late start");
  }
  return why;
}

TEST(UnseenSuiteTest, AtLeastFiveScenesEachOutsideTheTrainingDistribution) {
  int scenes = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(kRoot / "configs/scenarios/unseen")) {
    if (e.path().extension() != ".yaml") continue;
    const core::config::RunConfig c = runfiles::LoadRunConfig(e.path());
    EXPECT_FALSE(UnseenBecause(c.scenario).empty()) << e.path() << " is a training scene";
    EXPECT_EQ(c.run.seed, 3001u) << e.path();
    EXPECT_NE(Text(kRoot / "configs/scenarios/unseen/README.md").find(e.path().filename().string()),
              std::string::npos)
        << e.path() << " is not explained in the README";
    ++scenes;
  }
  EXPECT_GE(scenes, 5);
  // The training configs themselves are not unseen (the predicate can tell them apart).
  for (const char* f : {"configs/experiments/formation_learn.yaml",
                        "configs/scenarios/formation_side.yaml"}) {
    EXPECT_TRUE(UnseenBecause(runfiles::LoadRunConfig(kRoot / f).scenario).empty()) << f;
  }
}

TEST(UnseenSuiteTest, TrainingNeverReadsIt) {
  const std::string script = Text(kRoot / "tools/train_formation_policy.sh");
  ASSERT_FALSE(script.empty());
  EXPECT_EQ(script.find("unseen"), std::string::npos);
  // Every config the script names, and the configs those name, stay clear of the suite.
  const std::regex config_path(R"(configs/[A-Za-z0-9_/.-]+\.yaml)");
  std::set<std::string> named;
  for (std::sregex_iterator i(script.begin(), script.end(), config_path), end; i != end; ++i) {
    named.insert(i->str());
  }
  ASSERT_FALSE(named.empty());
  for (const std::string& f : named) {
    const std::string text = Text(kRoot / f);
    ASSERT_FALSE(text.empty()) << f;
    EXPECT_EQ(text.find("unseen"), std::string::npos) << f;
  }
}

// The generated training config (configs/experiments/formation_learn_generated.yaml): over
// 10 000 episodes no obstacle starts within its spawn clearance of a robot's start disc.
TEST(GeneratedTrainingConfigTest, NoEpisodeStartsWithAnObstacleOnARobot) {
  const core::config::RunConfig c =
      runfiles::LoadRunConfig(kRoot / "configs/experiments/formation_learn_generated.yaml");
  ASSERT_TRUE(c.scenario.generator.enabled);
  const double robot_radius_m = c.scenario.formations.front().robots.front().radius_m;
  for (int e = 0; e < 10000; ++e) {
    const core::formation::EpisodeScenario ep = core::formation::GenerateEpisode(c.scenario, 1, e);
    for (const core::formation::ObstaclePlan& o : ep.obstacles) {
      for (const core::formation::RobotStart& r : ep.robots) {
        ASSERT_GE((o.start_m - r.p_m).norm(),
                  o.radius_m + robot_radius_m + c.scenario.obstacles.spawn_clearance_m)
            << "episode " << e;
      }
    }
  }
}

}  // namespace
}  // namespace swarm
