#pragma once
/// Scenario configuration: everything the world and the agents need to know about a task.
///
/// Plain structs with in-class defaults (STYLE.md principle 2). The YAML keys are exactly the
/// member names (scenario_schema.hpp, docs/config.md), so units are in the names. Frames: the world
/// frame has its origin at the arena centre, x to the right, y up; headings in rad from +x.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/config_issue.hpp"
#include "core/control/consensus.hpp"
#include "core/control/graph.hpp"
#include "core/control/unicycle.hpp"

namespace swarm::core::config {

/// Axis-aligned rectangular arena centred at the origin.
struct ArenaConfig {
  double width_m{10.0};   ///< extent along x [m], > 0
  double height_m{10.0};  ///< extent along y [m], > 0
  bool walls{true};       ///< four wall boxes on the boundary; touching one is a collision
};

/// One formation robot.
struct RobotConfig {
  Eigen::Vector2d offset_m{Eigen::Vector2d::Zero()};  ///< p_id relative to the formation point
  double radius_m{0.1};                               ///< safe radius r_i (paper VII-D: 0.1), > 0
};

/// A formation: robots that share a communication graph and move their formation point from
/// `start_m` to `goal_m`. Robot i starts at start_m + offset_i (+ jitter) and its goal is
/// goal_m + offset_i, so d_ij = offset_i - offset_j (Eq. 13).
struct FormationConfig {
  Eigen::Vector2d start_m{Eigen::Vector2d::Zero()};  ///< formation point at the start [m]
  Eigen::Vector2d goal_m{Eigen::Vector2d::Zero()};   ///< formation point at the goal [m]
  double start_heading_rad{0.0};                     ///< initial heading of every robot [rad]
  double start_jitter_m{0.0};  ///< each start is displaced uniformly in a disc of this radius, >= 0
  control::Topology topology{control::Topology::kComplete};
  /// kCustom only: n x n weights, adjacency[i][j] = a_ij (> 0 iff robot i receives robot j),
  /// local robot indices. Must be empty for named topologies.
  std::vector<std::vector<double>> adjacency;
  std::vector<RobotConfig> robots;  ///< at least one
};

/// Scripted obstacle motion patterns (paper Fig. 7 plus random crossings). Geometry is given in
/// a frame whose +x axis is the main travel direction of the formations (the world frame).
enum class ObstaclePattern {
  kNone,            ///< no dynamic obstacles (count must be 0)
  kOpposite,        ///< start at x = +spawn_distance, drive along -x (head-on, Fig. 7 top)
  kSide,            ///< start at y = -spawn_distance, drive along +y (crossing, Fig. 7 middle)
  kSpread,          ///< start near the origin, drive radially outwards (Fig. 7 bottom)
  kRandomCrossing,  ///< start on the circle of radius spawn_distance, cross to about the far side
  kStatic,  ///< stand still for the whole episode at points drawn along the first formation's
            ///< route (the middle half of it, up to lateral_spread across it)
};

/// "none", "opposite", "side", "spread", "random_crossing", "static"; nullopt otherwise.
std::optional<ObstaclePattern> ObstaclePatternFromName(std::string_view name);
std::string_view ObstaclePatternName(ObstaclePattern pattern);

/// Dynamic obstacles: discs driving in a straight line at constant speed from their start to their
/// goal (then standing still), generated per episode from the seed (core/formation/scenario.hpp).
struct ObstaclesConfig {
  ObstaclePattern pattern{ObstaclePattern::kNone};
  int count{0};                  ///< m >= 0 (0 iff pattern none)
  double radius_m{0.1};          ///< safe radius (paper VII-D: 0.1), > 0
  double speed_mps{0.4};         ///< nominal speed, > 0
  double spawn_distance_m{3.5};  ///< distance of starts (or goals, for spread) from the origin, > 0
  double lateral_spread_m{
      1.0};                   ///< opposite/side: starts spread over [-s, s] across the path, >= 0
  double jitter_m{0.2};       ///< uniform random displacement of starts and goals, >= 0
  double speed_jitter{0.2};   ///< speed drawn uniformly in speed * [1 - j, 1 + j], in [0, 1)
  double start_delay_s{0.0};  ///< obstacles stand still for this long, >= 0
  /// No obstacle starts within this clearance of a robot's start disc: a start with
  /// ||p_o - p_i|| < r_o + r_i + spawn_clearance_m is redrawn (core/formation/scenario.hpp), >= 0.
  double spawn_clearance_m{0.2};
};

/// Shapes of the generated formations (core/formation/scenario.hpp MakeFormationRobots).
enum class FormationShape {
  kSquare,    ///< a grid of ceil(sqrt(n)) columns, rows filled front to back
  kLine,      ///< abreast: one row across the direction of travel
  kTriangle,  ///< rows of 1, 2, 3, ... robots, the apex in front
};
/// "square", "line", "triangle"; nullopt otherwise.
std::optional<FormationShape> FormationShapeFromName(std::string_view name);
std::string_view FormationShapeName(FormationShape shape);

/// One entry of the generator's pattern list (YAML `{pattern: side}`).
struct PatternChoice {
  ObstaclePattern pattern{ObstaclePattern::kSide};
};
/// One entry of the generator's shape list (YAML `{shape: line}`).
struct ShapeChoice {
  FormationShape shape{FormationShape::kSquare};
};

/// The scenario generator (issue 20): with `enabled`, each episode draws its obstacles' pattern
/// (uniformly from `patterns`), how many of the obstacles.count bodies move in it (uniformly in
/// [min_obstacles, max_obstacles]; the others stand parked outside the arena) and their nominal
/// speed (uniformly in [min_speed_mps, max_speed_mps], then obstacles.speed_jitter); the rest of
/// `obstacles` (spawn distance, spreads, jitters, radius, clearance) is kept. Off: the episode is
/// generated from `obstacles` or `obstacle_mix` exactly as without a generator.
/// The formation's shape and size are fixed per run (the process layout, core/formation/layout.hpp,
/// is built once), so `shapes`, the robot count and the spacing are drawn per scenario variant
/// (core/formation/scenario.hpp DrawScenarioVariant), not per episode.
struct ScenarioGeneratorConfig {
  bool enabled{false};
  std::vector<PatternChoice> patterns;  ///< non-empty when enabled; not `none`
  int min_obstacles{2};                 ///< >= 1
  int max_obstacles{8};                 ///< in [min_obstacles, obstacles.count]
  double min_speed_mps{0.2};            ///< > 0
  double max_speed_mps{0.7};            ///< >= min_speed_mps
  std::vector<ShapeChoice> shapes;      ///< variants: non-empty to draw formations
  int min_robots{3};                    ///< variants: >= 1
  int max_robots{6};                    ///< variants: >= min_robots
  double min_spacing_m{0.5};            ///< variants: distance of neighbouring robots, > 0
  double max_spacing_m{0.7};            ///< variants: >= min_spacing_m
};

/// A static axis-aligned box obstacle (optional).
struct StaticBoxConfig {
  Eigen::Vector2d center_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d size_m{Eigen::Vector2d::Ones()};  ///< full extents, > 0
};

/// Eq. 16 reward values (paper VI-D).
struct RewardConfig {
  double goal{1.0};         ///< on the tick a robot arrives at its goal
  double collision{-0.25};  ///< when ||p_i - p_j|| < r_i + r_j (DESIGN.md §6)
  double step{-0.01};       ///< otherwise, while not yet arrived
};

/// Discrete action set of the learned policy: every (speed delta, heading delta) pair is one
/// action a = [dv, dpsi] added to the consensus command (Eq. 14). Index = iv * |heading| + ipsi.
/// The paper gives no discretisation. Speeds: -0.5 m/s stops a robot that the consensus drives
/// at full speed (a crossing stream of obstacles is often passed by waiting), -0.25 halves it,
/// +0.25 helps a robot that the consensus has slowed. Headings: up to the 0.2 pi turn limit.
struct ActionSetConfig {
  std::vector<double> speed_deltas_mps{-0.5, -0.25, 0.0, 0.25};
  std::vector<double> heading_deltas_rad{
      -0.2 * 3.14159265358979323846, -0.1 * 3.14159265358979323846, 0.0,
      0.1 * 3.14159265358979323846, 0.2 * 3.14159265358979323846};
};

/// Parameters of the scripted avoidance policy (robot_agent/policy.hpp).
struct ScriptedPolicyConfig {
  double horizon_s{3.0};        ///< collisions further ahead than this are ignored [s], > 0
  double margin_m{0.1};         ///< clearance wanted beyond r_i + r_j [m], >= 0
  double safety_weight_m{0.5};  ///< cost w / t_c of a collision t_c seconds ahead [m], > 0
};

/// Parameters of the ORCA policy (robot_agent/orca_policy.hpp), also the epistemic gate's ORCA
/// fallback. Defaults tuned for the Fig. 7 scenarios (dt 0.2 s, v_max 0.5 m/s, radii 0.1 m,
/// obstacles at 0.32-0.48 m/s, 10 x 10 m arena) on seed 2 and reported on seed 1 in
/// docs/results/orca.md: success is flat for horizons of 5-8 s; shorter horizons dodge too late,
/// and margins above 0.05 m close the gaps between obstacle lanes.
struct OrcaPolicyConfig {
  double time_horizon_s{5.0};         ///< tau against robots and obstacles [s], > 0
  double static_time_horizon_s{1.0};  ///< tau against walls and boxes [s], > 0
  double neighbour_distance_m{3.0};   ///< bodies beyond this centre distance are ignored [m], > 0
  int max_neighbours{7};              ///< at most this many nearest bodies (7: all of Fig. 7), >= 1
  double radius_margin_m{0.05};       ///< added to r_i + r_j in the tau half-planes [m], >= 0
};

/// Parameters of the lookahead planner (core/formation/lookahead_planner.hpp), the epistemic
/// gate's `lookahead` fallback: a unicycle-aware search over turn-and-drive manoeuvres held over
/// a horizon of several ticks, with every other body at its forecast velocity.
struct LookaheadPlannerConfig {
  double horizon_s{3.0};           ///< manoeuvres are rolled out this far [s] (whole ticks), > 0
  double teammate_horizon_s{1.0};  ///< teammates are avoided this far ahead only [s], > 0
  double margin_m{0.05};           ///< clearance wanted beyond r_i + r_j [m], >= 0
  int headings{24};                ///< target headings, evenly around the circle, >= 4
  int speeds{5};                   ///< speeds, evenly from 0 to v_max, >= 2
  int detour_switches{2};          ///< detours resume the consensus heading at k/(this+1), >= 0
  double comfort_m{0.3};           ///< clearance below which a manoeuvre pays [m], > 0
  double clearance_weight_m{0.5};  ///< cost at zero clearance, in metres of lost progress, >= 0
};

/// Bounds on the size of a scenario (exit 2 naming the field beyond them): steps per episode,
/// moving obstacles, static boxes.
inline constexpr int kMaxSteps = 1'000'000;
inline constexpr int kMaxObstacles = 1000;
inline constexpr std::size_t kMaxStaticBoxes = 1000;
/// Bound on the robots of a generated formation (ScenarioGeneratorConfig::max_robots).
inline constexpr int kMaxGeneratedRobots = 64;

struct ScenarioConfig {
  std::string name{"unnamed"};
  double dt_s{0.2};    ///< tick length (paper VII-D: 0.2 s), > 0
  int max_steps{500};  ///< ticks per episode before a timeout (paper VII-D: 500), > 0
  ArenaConfig arena;
  double goal_tolerance_m{0.05};   ///< a robot is at its goal when ||p - p_g|| <= this, > 0
  double near_miss_margin_m{0.1};  ///< clearance below this (and >= 0) is a near miss, > 0
  control::UnicycleLimits unicycle;
  control::ConsensusGains consensus;
  RewardConfig reward;
  ActionSetConfig actions;
  ScriptedPolicyConfig scripted;
  OrcaPolicyConfig orca;
  LookaheadPlannerConfig lookahead;
  std::vector<FormationConfig> formations;  ///< at least one
  ObstaclesConfig obstacles;
  /// Optional: each episode's obstacles move as one of these, drawn uniformly per episode (e.g.
  /// the three Fig. 7 patterns to train one policy for all). Every entry has obstacles.count
  /// bodies of obstacles.radius_m; `obstacles` still fixes those two.
  std::vector<ObstaclesConfig> obstacle_mix;
  std::vector<StaticBoxConfig> static_boxes;
  /// Optional per-episode generator (off by default; excludes obstacle_mix).
  ScenarioGeneratorConfig generator;
};

/// Total number of formation robots over all formations.
int RobotCount(const ScenarioConfig& scenario);

/// All problems of a scenario; paths start with `prefix` (e.g. "scenario."). Checks ranges, sizes
/// of custom adjacencies, that every formation graph has a spanning tree, and that pattern and
/// count agree.
ConfigIssues Validate(const ScenarioConfig& scenario, const std::string& prefix = "");

}  // namespace swarm::core::config
