// The scenario generator of issue 20 (core/formation/scenario.hpp): per-episode draws of the
// pattern, moving count and speed, the spawn clearance (redraw, then a clear error), and the
// formation shapes of scenario variants.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

#include "core/config/scenario_config.hpp"
#include "core/formation/scenario.hpp"

namespace swarm::core::formation {
namespace {

using config::ObstaclePattern;

// The shipped formation: a 0.6 m square of four robots starting at (-3.5, 0), the Fig. 7 start.
config::ScenarioConfig Square(ObstaclePattern pattern, int count) {
  config::ScenarioConfig s;
  config::FormationConfig f;
  f.start_m = {-3.5, 0.0};
  f.goal_m = {3.5, 0.0};
  f.start_jitter_m = 0.05;
  for (double x : {0.3, -0.3}) {
    for (double y : {0.3, -0.3}) f.robots.push_back({{x, y}, 0.1});
  }
  s.formations.push_back(f);
  s.obstacles.pattern = pattern;
  s.obstacles.count = count;
  return s;
}

config::ScenarioConfig Generated() {
  config::ScenarioConfig s = Square(ObstaclePattern::kRandomCrossing, 8);
  s.generator.enabled = true;
  for (auto p : {ObstaclePattern::kOpposite, ObstaclePattern::kSide, ObstaclePattern::kSpread,
                 ObstaclePattern::kRandomCrossing, ObstaclePattern::kStatic}) {
    s.generator.patterns.push_back({p});
  }
  return s;
}

// Smallest clearance between an obstacle's start and a robot's start disc (negative: overlap).
double StartClearance(const EpisodeScenario& e, double robot_radius_m) {
  double c = INFINITY;
  for (const ObstaclePlan& o : e.obstacles) {
    for (const RobotStart& r : e.robots) {
      c = std::min(c, (o.start_m - r.p_m).norm() - o.radius_m - robot_radius_m);
    }
  }
  return c;
}

// The issue's bug: random crossings spawn on the circle where the formations start. Before the
// redraw about 4 in 100 such episodes started with an obstacle on a robot; over 10 000 generated
// episodes (every pattern, 2-8 moving obstacles) none starts within spawn_clearance_m.
TEST(ScenarioGeneratorTest, NoGeneratedEpisodeStartsWithAnObstacleOnARobot) {
  const config::ScenarioConfig s = Generated();
  ASSERT_TRUE(config::Validate(s).empty());
  for (int e = 0; e < 10000; ++e) {
    const EpisodeScenario ep = GenerateEpisode(s, 7, e);
    ASSERT_GE(StartClearance(ep, 0.1), s.obstacles.spawn_clearance_m) << "episode " << e;
  }
  const config::ScenarioConfig crossing = Square(ObstaclePattern::kRandomCrossing, 8);
  for (int e = 0; e < 10000; ++e) {
    ASSERT_GE(StartClearance(GenerateEpisode(crossing, 7, e), 0.1),
              crossing.obstacles.spawn_clearance_m)
        << "random_crossing episode " << e;
  }
}

// Without the clearance (0 m it keeps only no overlap), more starts are allowed: the redraw is
// what moves them. With it, a spawn that lands on the formation is drawn again, so the starts
// differ from those drawn with the clearance off in some episode.
TEST(ScenarioGeneratorTest, TheClearanceRedrawsStartsNearTheFormation) {
  config::ScenarioConfig loose = Square(ObstaclePattern::kRandomCrossing, 8);
  loose.obstacles.spawn_clearance_m = -1e9;  // below any distance: never redraws
  const config::ScenarioConfig strict = Square(ObstaclePattern::kRandomCrossing, 8);
  int overlapping = 0;
  int changed = 0;
  for (int e = 0; e < 500; ++e) {
    const EpisodeScenario a = GenerateEpisode(loose, 3, e);
    const EpisodeScenario b = GenerateEpisode(strict, 3, e);
    if (StartClearance(a, 0.1) < 0.0) ++overlapping;
    if (a.obstacles.front().start_m != b.obstacles.front().start_m ||
        a.obstacles.back().start_m != b.obstacles.back().start_m) {
      ++changed;
    }
  }
  // 500 episodes of 8 crossings: the issue measured about 4 % of episodes overlapping; at least
  // a few here, whatever the seed's luck (a zero would mean the bug cannot show).
  EXPECT_GT(overlapping, 3);
  EXPECT_GE(changed, overlapping);
}

TEST(ScenarioGeneratorTest, ImpossibleRangesAreAClearError) {
  config::ScenarioConfig s = Square(ObstaclePattern::kRandomCrossing, 2);
  s.obstacles.spawn_clearance_m = 20.0;  // more than the arena: no start is ever clear
  try {
    GenerateEpisode(s, 1, 4);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("episode 4"), std::string::npos) << what;
    EXPECT_NE(what.find("obstacle 0"), std::string::npos) << what;
    EXPECT_NE(what.find("random_crossing"), std::string::npos) << what;
    EXPECT_NE(what.find("spawn_clearance_m"), std::string::npos) << what;
  }
}

TEST(ScenarioGeneratorTest, EachEpisodeDrawsPatternCountAndSpeedFromTheRanges) {
  config::ScenarioConfig s = Generated();
  s.obstacles.speed_jitter = 0.0;
  std::set<int> counts;
  int statics = 0;
  for (int e = 0; e < 400; ++e) {
    const EpisodeScenario ep = GenerateEpisode(s, 11, e);
    ASSERT_EQ(ep.obstacles.size(), 8u);  // the run's bodies, whatever moves
    int moving = 0;
    for (const ObstaclePlan& o : ep.obstacles) {
      const bool parked = o.start_m.x() > 0.5 * s.arena.width_m;
      if (parked) {
        EXPECT_EQ(o.speed_mps, 0.0);
        EXPECT_EQ(o.start_m, o.goal_m);
        continue;
      }
      ++moving;
      if (o.speed_mps == 0.0) {
        ++statics;
        EXPECT_EQ(o.start_m, o.goal_m);
      } else {
        EXPECT_GE(o.speed_mps, s.generator.min_speed_mps);
        EXPECT_LE(o.speed_mps, s.generator.max_speed_mps);
      }
    }
    EXPECT_GE(moving, s.generator.min_obstacles);
    EXPECT_LE(moving, s.generator.max_obstacles);
    counts.insert(moving);
  }
  EXPECT_EQ(counts.size(), 7u);  // 2..8, 400 draws of 7 values
  EXPECT_GT(statics, 0);
}

TEST(ScenarioGeneratorTest, ValidateNamesBadRanges) {
  config::ScenarioConfig s = Generated();
  s.generator.max_obstacles = 9;  // > obstacles.count
  s.generator.min_speed_mps = 0.8;  // > max
  s.generator.patterns.push_back({ObstaclePattern::kNone});
  const config::ConfigIssues issues = config::Validate(s, "scenario.");
  std::set<std::string> fields;
  for (const config::ConfigIssue& i : issues) fields.insert(i.field);
  EXPECT_TRUE(fields.count("scenario.generator.max_obstacles"));
  EXPECT_TRUE(fields.count("scenario.generator.max_speed_mps"));
  EXPECT_TRUE(fields.count("scenario.generator.patterns[5].pattern"));
}

// Neighbouring robots are spacing apart, the shape is centred, and the counts are right.
TEST(ScenarioGeneratorTest, FormationShapesAreCentredAndSpaced) {
  for (auto shape : {config::FormationShape::kSquare, config::FormationShape::kLine,
                     config::FormationShape::kTriangle}) {
    for (int n = 1; n <= 6; ++n) {
      const auto robots = MakeFormationRobots(shape, n, 0.6, 0.1);
      ASSERT_EQ(static_cast<int>(robots.size()), n);
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      double nearest = INFINITY;
      for (std::size_t i = 0; i < robots.size(); ++i) {
        mean += robots[i].offset_m;
        EXPECT_EQ(robots[i].radius_m, 0.1);
        for (std::size_t j = 0; j < i; ++j) {
          nearest = std::min(nearest, (robots[i].offset_m - robots[j].offset_m).norm());
        }
      }
      EXPECT_LT(mean.norm(), 1e-12) << config::FormationShapeName(shape) << n;
      if (n > 1) {
        EXPECT_NEAR(nearest, 0.6, 1e-12) << config::FormationShapeName(shape) << n;
      }
    }
  }
  // A line is abreast (one x), a triangle of 3 has its apex in front.
  for (const auto& r : MakeFormationRobots(config::FormationShape::kLine, 4, 0.5, 0.1)) {
    EXPECT_NEAR(r.offset_m.x(), 0.0, 1e-12);
  }
  const auto tri = MakeFormationRobots(config::FormationShape::kTriangle, 3, 0.5, 0.1);
  EXPECT_GT(tri[0].offset_m.x(), tri[1].offset_m.x());
  EXPECT_NEAR(tri[1].offset_m.x(), tri[2].offset_m.x(), 1e-12);
}

TEST(ScenarioGeneratorTest, VariantsDrawShapeCountAndSpacingDeterministically) {
  config::ScenarioConfig base = Generated();
  for (auto shape : {config::FormationShape::kSquare, config::FormationShape::kLine,
                     config::FormationShape::kTriangle}) {
    base.generator.shapes.push_back({shape});
  }
  std::set<std::string> names;
  for (int v = 0; v < 60; ++v) {
    const config::ScenarioConfig s = DrawScenarioVariant(base, 5, v);
    EXPECT_EQ(s.name, DrawScenarioVariant(base, 5, v).name);
    const int n = static_cast<int>(s.formations.front().robots.size());
    EXPECT_GE(n, base.generator.min_robots);
    EXPECT_LE(n, base.generator.max_robots);
    EXPECT_TRUE(config::Validate(s).empty()) << s.name;
    names.insert(s.name);
  }
  EXPECT_GT(names.size(), 9u);  // 3 shapes x 4 counts = 12 kinds, 60 draws
  base.generator.shapes.clear();
  EXPECT_THROW(DrawScenarioVariant(base, 5, 0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::formation
