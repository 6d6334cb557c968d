#pragma once
/// Per-episode scenario generation: initial robot states and the scripted obstacle trajectories,
/// deterministic per (seed, episode) through core/math/rng.hpp.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/config/scenario_config.hpp"

namespace swarm::core::formation {

/// Stream id of scenario generation in DeriveSeed(seed, {kScenarioStream, episode}).
inline constexpr std::uint64_t kScenarioStream = 0x5CE7A10;

/// Initial state of a formation robot.
struct RobotStart {
  Eigen::Vector2d p_m{Eigen::Vector2d::Zero()};
  double heading_rad{0.0};
};

/// A scripted obstacle: stands at start_m until delay_s, then drives straight to goal_m at
/// speed_mps and stays there.
struct ObstaclePlan {
  Eigen::Vector2d start_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d goal_m{Eigen::Vector2d::Zero()};
  double speed_mps{0.0};
  double delay_s{0.0};
  double radius_m{0.1};
};

struct EpisodeScenario {
  std::vector<RobotStart> robots;       ///< by global robot id
  std::vector<ObstaclePlan> obstacles;  ///< obstacle k has body id n + k
};

/// Generates episode `episode` (>= 0). Same (scenario, seed, episode) -> same result. Jittered
/// robot starts are redrawn (up to 100 times) until they keep 5 cm clear of earlier robots.
/// The episode's obstacles follow, in this order of precedence, the generator's draw
/// (scenario.generator: pattern, moving count and nominal speed drawn per episode; the bodies
/// beyond the moving count stand parked outside the arena), one obstacle_mix entry drawn
/// uniformly, or `obstacles`. An obstacle whose start comes within spawn_clearance_m of a robot's
/// start disc (||p_o - p_i|| < r_o + r_i + clearance) is redrawn, up to 100 draws; then
/// std::invalid_argument names the scenario, seed, episode, obstacle and pattern (the ranges leave
/// no free start). A first draw that is clear consumes the random stream as before the redraw
/// existed, so scenarios that never overlapped (the Fig. 7 ones) generate the same episodes.
EpisodeScenario GenerateEpisode(const config::ScenarioConfig& scenario, std::uint64_t seed,
                                int episode);

/// Scenario variant `variant` of a generator (scenario.generator.shapes, min/max_robots,
/// min/max_spacing_m): `base` with every formation's robots replaced by one drawn shape, robot
/// count and spacing (MakeFormationRobots; the first robot's radius; a custom topology becomes
/// complete), named base.name + "_" + shape + count. Deterministic per (base, seed, variant).
/// The process layout is built once per run, so shapes vary per run, not per episode. Throws
/// std::invalid_argument without shapes or formations.
config::ScenarioConfig DrawScenarioVariant(const config::ScenarioConfig& base, std::uint64_t seed,
                                           int variant);

/// Offsets of n robots [m] in `shape`, neighbours spacing_m apart, centred on the formation
/// point (mean offset 0), front towards +x. Throws std::invalid_argument unless n >= 1 and
/// spacing_m > 0.
std::vector<config::RobotConfig> MakeFormationRobots(config::FormationShape shape, int n,
                                                     double spacing_m, double radius_m);

/// Position [m] and velocity [m/s] of a planned obstacle at time t_s >= 0 since the reset.
void ObstacleAt(const ObstaclePlan& plan, double t_s, Eigen::Vector2d* p_m, Eigen::Vector2d* v_mps);

}  // namespace swarm::core::formation
