#include "core/formation/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/math/rng.hpp"

namespace swarm::core::formation {
namespace {

// U[0, 1) from the top 53 bits: the same numbers with every standard library (the standard
// distributions' algorithms are implementation-defined).
// Inlining is pinned: the compiler may fuse a multiply and an add (FMA) only within one function
// body, so where the helpers are inlined decides the last bit of an episode's numbers. An
// obstacle's jitter is never inlined (its sum with the start or goal stays a separate add, as the
// generator before issue 20 compiled it), the rest always is, so the Fig. 7 episodes stay bit for
// bit as they were
// (tests/learner/fig7_scenario_digest_test.cpp) whatever else this file holds.
// Uniform01 is math::UnitUniformFromBits(rng()) written out: calling that function here changes
// how this file's floating point compiles and so the Fig. 7 episodes (the digest test fails).
[[gnu::always_inline]] inline double Uniform01(math::Rng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

[[gnu::always_inline]] inline double Uniform(math::Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * Uniform01(rng);
}

// Uniform point in a disc of radius r.
[[gnu::always_inline]] inline Eigen::Vector2d InDisc(math::Rng& rng, double r) {
  const double rho = r * std::sqrt(Uniform01(rng));
  const double theta = 2.0 * std::numbers::pi * Uniform01(rng);
  return {rho * std::cos(theta), rho * std::sin(theta)};
}

// InDisc for an obstacle's start or goal, never inlined (file comment above).
[[gnu::noinline]] Eigen::Vector2d ObstacleJitter(math::Rng& rng, double r) {
  return InDisc(rng, r);
}

[[gnu::always_inline]] inline Eigen::Vector2d Polar(double r, double theta) {
  return {r * std::cos(theta), r * std::sin(theta)};
}

constexpr int kMaxStartDraws = 100;
constexpr double kStartClearance_m = 0.05;
constexpr int kMaxSpawnDraws = 100;
constexpr std::uint64_t kVariantStream = 0x5CE7A11;

// True if the obstacle's start keeps spawn_clearance_m to every robot's start disc.
bool ClearOfRobots(const ObstaclePlan& plan, const std::vector<RobotStart>& robots,
                   const std::vector<double>& radii, double clearance_m) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if ((plan.start_m - robots[i].p_m).norm() < plan.radius_m + radii[i] + clearance_m) {
      return false;
    }
  }
  return true;
}

// The obstacles of this episode: the generator's draw (pattern, moving count, nominal speed),
// else the mix's entry, else `obstacles`. Draws from rng only with a generator or a mix.
config::ObstaclesConfig EpisodeObstacles(const config::ScenarioConfig& scenario, math::Rng& rng) {
  const config::ScenarioGeneratorConfig& g = scenario.generator;
  if (g.enabled) {
    config::ObstaclesConfig o = scenario.obstacles;
    const std::size_t p = g.patterns.size();
    o.pattern = g.patterns[std::min(p - 1, static_cast<std::size_t>(static_cast<double>(p) *
                                                                   Uniform01(rng)))]
                    .pattern;
    o.count = g.min_obstacles + std::min(g.max_obstacles - g.min_obstacles,
                                         static_cast<int>((g.max_obstacles - g.min_obstacles + 1) *
                                                          Uniform01(rng)));
    o.speed_mps = Uniform(rng, g.min_speed_mps, g.max_speed_mps);
    return o;
  }
  const std::size_t mix = scenario.obstacle_mix.size();
  if (mix == 0) return scenario.obstacles;
  return scenario.obstacle_mix[std::min(
      mix - 1, static_cast<std::size_t>(static_cast<double>(mix) * Uniform01(rng)))];
}

// Obstacle body k of those the generator leaves out of an episode: standing in a row 1 m beyond
// the arena's top-right corner, where only the observation's farthest slots see it.
ObstaclePlan ParkedObstacle(const config::ScenarioConfig& scenario, int k) {
  ObstaclePlan plan;
  plan.radius_m = scenario.obstacles.radius_m;
  plan.start_m = {0.5 * scenario.arena.width_m + 1.0 + 4.0 * plan.radius_m * k,
                  0.5 * scenario.arena.height_m + 1.0};
  plan.goal_m = plan.start_m;
  return plan;
}

// Lane k of m, evenly spread over [-s, s] (centred lanes; m = 1 gives 0).
double Lane(int k, int m, double s) { return -s + 2.0 * s * (k + 0.5) / m; }

}  // namespace

EpisodeScenario GenerateEpisode(const config::ScenarioConfig& scenario, std::uint64_t seed,
                                int episode) {
  math::Rng rng = math::MakeRng(seed, {kScenarioStream, static_cast<std::uint64_t>(episode)});
  EpisodeScenario out;
  std::vector<double> radii;
  for (const config::FormationConfig& f : scenario.formations) {
    for (const config::RobotConfig& r : f.robots) {
      // Redraw a jittered start that would overlap an earlier robot (a bounded number of times:
      // with tiny offsets and big jitter no free spot may exist, and the episode then starts in
      // collision).
      Eigen::Vector2d p = f.start_m + r.offset_m + InDisc(rng, f.start_jitter_m);
      for (int attempt = 0; attempt < kMaxStartDraws && f.start_jitter_m > 0.0; ++attempt) {
        bool free = true;
        for (std::size_t j = 0; j < out.robots.size() && free; ++j) {
          free = (p - out.robots[j].p_m).norm() >= r.radius_m + radii[j] + kStartClearance_m;
        }
        if (free) break;
        p = f.start_m + r.offset_m + InDisc(rng, f.start_jitter_m);
      }
      out.robots.push_back({p, f.start_heading_rad});
      radii.push_back(r.radius_m);
    }
  }
  const config::ObstaclesConfig o = EpisodeObstacles(scenario, rng);
  const int m = o.count;
  const double d = o.spawn_distance_m;
  const double spread_rotation = Uniform(rng, 0.0, 2.0 * std::numbers::pi);
  const config::FormationConfig& route = scenario.formations.front();
  // One obstacle's random draw; with the pattern's fixed geometry the same calls in the same
  // order as before the redraw existed, so a first draw that is clear gives the same episode.
  auto draw = [&](int k) {
    ObstaclePlan plan;
    plan.radius_m = o.radius_m;
    plan.delay_s = o.start_delay_s;
    switch (o.pattern) {
      case config::ObstaclePattern::kNone:
        break;
      case config::ObstaclePattern::kOpposite: {
        const double y = Lane(k, m, o.lateral_spread_m);
        plan.start_m = {d, y};
        plan.goal_m = {-d, y};
        break;
      }
      case config::ObstaclePattern::kSide: {
        const double x = Lane(k, m, o.lateral_spread_m);
        plan.start_m = {x, -d};
        plan.goal_m = {x, d};
        break;
      }
      case config::ObstaclePattern::kSpread: {
        const double theta = spread_rotation + 2.0 * std::numbers::pi * k / m;
        plan.start_m = Eigen::Vector2d::Zero();
        plan.goal_m = Polar(d, theta);
        break;
      }
      case config::ObstaclePattern::kRandomCrossing: {
        const double theta = Uniform(rng, 0.0, 2.0 * std::numbers::pi);
        // Cross to roughly the far side: the exit is the antipode turned by up to +-0.5 rad.
        plan.start_m = Polar(d, theta);
        plan.goal_m = Polar(d, theta + std::numbers::pi + Uniform(rng, -0.5, 0.5));
        break;
      }
      case config::ObstaclePattern::kStatic: {
        // A point of the middle half of the route, up to lateral_spread_m across it.
        const Eigen::Vector2d path = route.goal_m - route.start_m;
        const Eigen::Vector2d across =
            path.norm() > 0.0 ? Eigen::Vector2d(Eigen::Vector2d(-path.y(), path.x()) / path.norm())
                              : Eigen::Vector2d(Eigen::Vector2d::UnitY());
        plan.start_m = route.start_m + Uniform(rng, 0.25, 0.75) * path +
                       Uniform(rng, -o.lateral_spread_m, o.lateral_spread_m) * across;
        break;
      }
    }
    plan.start_m += ObstacleJitter(rng, o.jitter_m);
    plan.goal_m += ObstacleJitter(rng, o.jitter_m);
    plan.speed_mps = o.speed_mps * Uniform(rng, 1.0 - o.speed_jitter, 1.0 + o.speed_jitter);
    if (o.pattern == config::ObstaclePattern::kStatic) {
      plan.goal_m = plan.start_m;
      plan.speed_mps = 0.0;
    }
    return plan;
  };
  for (int k = 0; k < m; ++k) {
    ObstaclePlan plan = draw(k);
    int draws = 1;
    while (!ClearOfRobots(plan, out.robots, radii, o.spawn_clearance_m)) {
      if (draws == kMaxSpawnDraws) {
        throw std::invalid_argument(
            "scenario '" + scenario.name + "', seed " + std::to_string(seed) + ", episode " +
            std::to_string(episode) + ": obstacle " + std::to_string(k) + " (pattern " +
            std::string(config::ObstaclePatternName(o.pattern)) + ") starts within " +
            "spawn_clearance_m of a robot's start disc in " + std::to_string(kMaxSpawnDraws) +
            " draws; the obstacle ranges (spawn_distance_m, lateral_spread_m, jitter_m) leave no "
            "free start beside the formations' starts");
      }
      plan = draw(k);
      ++draws;
    }
    out.obstacles.push_back(plan);
  }
  for (int k = m; k < scenario.obstacles.count; ++k) {
    out.obstacles.push_back(ParkedObstacle(scenario, k - m));
  }
  return out;
}

config::ScenarioConfig DrawScenarioVariant(const config::ScenarioConfig& base, std::uint64_t seed,
                                           int variant) {
  const config::ScenarioGeneratorConfig& g = base.generator;
  if (g.shapes.empty()) {
    throw std::invalid_argument("DrawScenarioVariant: scenario '" + base.name +
                                "' has no generator.shapes to draw from");
  }
  if (base.formations.empty()) {
    throw std::invalid_argument("DrawScenarioVariant: scenario '" + base.name +
                                "' has no formation to reshape");
  }
  math::Rng rng = math::MakeRng(seed, {kVariantStream, static_cast<std::uint64_t>(variant)});
  const std::size_t pick = std::min(
      g.shapes.size() - 1, static_cast<std::size_t>(static_cast<double>(g.shapes.size()) *
                                                    Uniform01(rng)));
  const int n = g.min_robots + std::min(g.max_robots - g.min_robots,
                                        static_cast<int>((g.max_robots - g.min_robots + 1) *
                                                         Uniform01(rng)));
  const double spacing = Uniform(rng, g.min_spacing_m, g.max_spacing_m);
  config::ScenarioConfig out = base;
  const double radius = base.formations.front().robots.front().radius_m;
  for (config::FormationConfig& f : out.formations) {
    f.robots = MakeFormationRobots(g.shapes[pick].shape, n, spacing, radius);
    f.adjacency.clear();
    if (f.topology == control::Topology::kCustom) f.topology = control::Topology::kComplete;
  }
  out.name = base.name + "_" + std::string(config::FormationShapeName(g.shapes[pick].shape)) +
             std::to_string(n);
  return out;
}

std::vector<config::RobotConfig> MakeFormationRobots(config::FormationShape shape, int n,
                                                     double spacing_m, double radius_m) {
  if (n < 1 || !(spacing_m > 0.0)) {
    throw std::invalid_argument("MakeFormationRobots: needs n >= 1 and spacing_m > 0");
  }
  // (row, column) of robot i; rows go backwards from the front (+x), columns across (y).
  std::vector<Eigen::Vector2d> grid;
  switch (shape) {
    case config::FormationShape::kLine:
      for (int i = 0; i < n; ++i) grid.push_back({0.0, i - 0.5 * (n - 1)});
      break;
    case config::FormationShape::kSquare: {
      const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
      const int rows = (n + columns - 1) / columns;
      for (int i = 0; i < n; ++i) {
        const int row = i / columns;
        const int in_row = std::min(columns, n - row * columns);
        grid.push_back({0.5 * (rows - 1) - row, (i % columns) - 0.5 * (in_row - 1)});
      }
      break;
    }
    case config::FormationShape::kTriangle: {
      int row = 0;
      int in_row = 0;
      for (int i = 0; i < n; ++i) {
        if (in_row == row + 1) {
          ++row;
          in_row = 0;
        }
        const int row_size = std::min(row + 1, n - row * (row + 1) / 2);
        grid.push_back({-static_cast<double>(row), in_row - 0.5 * (row_size - 1)});
        ++in_row;
      }
      break;
    }
  }
  // Centre on the formation point.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : grid) mean += p;
  mean /= static_cast<double>(n);
  std::vector<config::RobotConfig> robots;
  for (const Eigen::Vector2d& p : grid) robots.push_back({spacing_m * (p - mean), radius_m});
  return robots;
}

void ObstacleAt(const ObstaclePlan& plan, double t_s, Eigen::Vector2d* p_m,
                Eigen::Vector2d* v_mps) {
  const Eigen::Vector2d path = plan.goal_m - plan.start_m;
  const double length = path.norm();
  const double travelled = plan.speed_mps * std::max(0.0, t_s - plan.delay_s);
  if (length <= 0.0 || travelled >= length) {
    *p_m = plan.goal_m;
    v_mps->setZero();
    return;
  }
  const Eigen::Vector2d dir = path / length;
  *p_m = plan.start_m + travelled * dir;
  *v_mps = t_s >= plan.delay_s ? Eigen::Vector2d(plan.speed_mps * dir) : Eigen::Vector2d::Zero();
}

}  // namespace swarm::core::formation
