#pragma once
/// The schema of ScenarioConfig and its parts (YAML section `scenario`): every
/// field declared once with key, unit, range and meaning
/// (core/config/field_info.hpp says how it is used). Cross-field rules (pattern
/// vs count, custom adjacency shape and spanning tree, the mix's shared shape)
/// stay in Validate (scenario_config.cpp).

#include <concepts>
#include <type_traits>

#include "core/config/field_info.hpp"
#include "core/config/scenario_config.hpp"

namespace swarm::core::config {

/// True when T is U or const U: each VisitFields serves readers (const) and
/// writers alike.
template <typename T, typename U>
concept ConfigOf = std::same_as<std::remove_const_t<T>, U>;

inline constexpr control::Topology kTopologies[] = {
    control::Topology::kComplete, control::Topology::kRing, control::Topology::kChain,
    control::Topology::kLeaderFollower, control::Topology::kCustom};
inline constexpr EnumSpec<control::Topology> kTopologySpec{control::TopologyFromName,
                                                           control::TopologyName, kTopologies};

inline constexpr ObstaclePattern kObstaclePatterns[] = {
    ObstaclePattern::kNone, ObstaclePattern::kOpposite, ObstaclePattern::kSide,
    ObstaclePattern::kSpread, ObstaclePattern::kRandomCrossing, ObstaclePattern::kStatic};
inline constexpr EnumSpec<ObstaclePattern> kObstaclePatternSpec{
    ObstaclePatternFromName, ObstaclePatternName, kObstaclePatterns};

inline constexpr FormationShape kFormationShapes[] = {
    FormationShape::kSquare, FormationShape::kLine, FormationShape::kTriangle};
inline constexpr EnumSpec<FormationShape> kFormationShapeSpec{
    FormationShapeFromName, FormationShapeName, kFormationShapes};

template <ConfigOf<ArenaConfig> S, typename V>
void VisitFields(S& a, V& v) {
  v.Field(a.width_m, {"width_m", "m", Positive(), "arena extent along x, centred at the origin"});
  v.Field(a.height_m, {"height_m", "m", Positive(), "arena extent along y"});
  v.Field(a.walls, Plain("walls", "four wall boxes on the boundary; touching one is a collision"));
}

template <ConfigOf<control::UnicycleLimits> S, typename V>
void VisitFields(S& u, V& v) {
  v.Field(u.v_max_mps, {"v_max_mps", "m/s", Positive(), "maximum forward speed (Eq. 14)"});
  v.Field(u.max_turn_rad, {"max_turn_rad", "rad per step", Positive(),
                           "maximum heading change per tick (paper VII-D: 0.2 pi)"});
}

template <ConfigOf<control::ConsensusGains> S, typename V>
void VisitFields(S& c, V& v) {
  v.Field(c.alpha, {"alpha", "", {0.0, 1.0, true, false}, "weight of the neighbour term (Eq. 13)"});
  v.Field(c.beta, {"beta", "1/s", Closed(0.0), "goal attraction (Eq. 13)"});
  v.Field(c.gamma, {"gamma", "1/s", Positive(), "formation-error gain (Eq. 13)"});
  v.Field(c.normalize_by_degree,
          Plain("normalize_by_degree", "divide the neighbour sum by the in-degree (Eq. 1)"));
}

template <ConfigOf<RewardConfig> S, typename V>
void VisitFields(S& r, V& v) {
  v.Field(r.goal, {"goal", "", Finite(), "Eq. 16 reward on the tick a robot reaches its goal"});
  v.Field(r.collision, {"collision", "", Finite(), "Eq. 16 reward of a collision"});
  v.Field(r.step, {"step", "", Finite(), "Eq. 16 reward of every other tick before arrival"});
}

template <ConfigOf<ActionSetConfig> S, typename V>
void VisitFields(S& a, V& v) {
  v.Field(a.speed_deltas_mps, FieldInfo("speed_deltas_mps", "m/s", Finite(),
                                        "speed changes of the learned policy's actions")
                                  .NonEmpty());
  v.Field(a.heading_deltas_rad,
          FieldInfo("heading_deltas_rad", "rad", Finite(),
                    "heading changes of the actions; action = speed index * count + heading index")
              .NonEmpty());
}

template <ConfigOf<ScriptedPolicyConfig> S, typename V>
void VisitFields(S& p, V& v) {
  v.Field(p.horizon_s,
          {"horizon_s", "s", Positive(), "scripted policy: collisions further ahead are ignored"});
  v.Field(p.margin_m, {"margin_m", "m", Closed(0.0),
                       "scripted policy: clearance wanted beyond the sum of the radii"});
  v.Field(p.safety_weight_m, {"safety_weight_m", "m", Positive(),
                              "scripted policy: cost w / t_c of a collision t_c seconds ahead"});
}

template <ConfigOf<OrcaPolicyConfig> S, typename V>
void VisitFields(S& p, V& v) {
  v.Field(p.time_horizon_s, {"time_horizon_s", "s", Positive(),
                             "ORCA policy: tau against robots and obstacles"});
  v.Field(p.static_time_horizon_s, {"static_time_horizon_s", "s", Positive(),
                                    "ORCA policy: tau against walls and static boxes"});
  v.Field(p.neighbour_distance_m, {"neighbour_distance_m", "m", Positive(),
                                   "ORCA policy: bodies beyond this centre distance are ignored"});
  v.Field(p.max_neighbours, {"max_neighbours", "", Closed(1, 1000000),
                             "ORCA policy: at most this many nearest bodies"});
  v.Field(p.radius_margin_m, {"radius_margin_m", "m", Closed(0.0),
                              "ORCA policy: added to the sum of the radii in the tau half-planes"});
}

template <ConfigOf<LookaheadPlannerConfig> S, typename V>
void VisitFields(S& p, V& v) {
  v.Field(p.horizon_s, {"horizon_s", "s", Positive(), "lookahead planner: manoeuvres are rolled "
                                                      "out this far (at least one tick)"});
  v.Field(p.teammate_horizon_s, {"teammate_horizon_s", "s", Positive(),
                                 "lookahead planner: teammates are avoided this far ahead only"});
  v.Field(p.margin_m, {"margin_m", "m", Closed(0.0),
                       "lookahead planner: clearance wanted beyond the sum of the radii"});
  v.Field(p.headings, {"headings", "", Closed(4, 360),
                       "lookahead planner: target headings, evenly around the circle"});
  v.Field(p.speeds, {"speeds", "", Closed(2, 100),
                     "lookahead planner: speeds, evenly from 0 to v_max"});
  v.Field(p.detour_switches, {"detour_switches", "", Closed(0, 10),
                              "lookahead planner: detours resume the consensus heading after "
                              "k / (this + 1) of the horizon, k = 1..this"});
  v.Field(p.comfort_m, {"comfort_m", "m", Positive(),
                        "lookahead planner: clearance below which a manoeuvre pays"});
  v.Field(p.clearance_weight_m,
          {"clearance_weight_m", "m", Closed(0.0),
           "lookahead planner: cost at zero clearance, in metres of progress"});
}

template <ConfigOf<RobotConfig> S, typename V>
void VisitFields(S& r, V& v) {
  v.Field(r.offset_m, {"offset_m", "m", Finite(), "p_id, relative to the formation point"});
  v.Field(r.radius_m, {"radius_m", "m", Positive(), "safe radius r_i (paper VII-D: 0.1)"});
}

template <ConfigOf<FormationConfig> S, typename V>
void VisitFields(S& f, V& v) {
  v.Field(f.start_m, {"start_m", "m", Finite(), "formation point at the start"});
  v.Field(f.goal_m, {"goal_m", "m", Finite(), "formation point at the goal"});
  v.Field(f.start_heading_rad,
          {"start_heading_rad", "rad", Finite(), "initial heading of every robot, from +x"});
  v.Field(f.start_jitter_m, {"start_jitter_m", "m", Closed(0.0),
                             "each start is displaced uniformly in a disc of this radius"});
  v.Enum(f.topology, Plain("topology", "communication graph of the formation's robots"),
         kTopologySpec);
  v.Field(f.adjacency,
          FieldInfo("adjacency", "", Closed(0.0),
                    "custom topology only: n x n weights a_ij (> 0 iff robot i receives j), zero "
                    "diagonal, with a directed spanning tree; empty otherwise"));
  v.StructList(f.robots,
               Plain("robots", "the formation's robots, local index = position in the list")
                   .NonEmpty()
                   .Required()
                   .Flow());
}

template <ConfigOf<ObstaclesConfig> S, typename V>
void VisitFields(S& o, V& v) {
  v.Enum(o.pattern, Plain("pattern", "motion pattern of the dynamic obstacles (paper Fig. 7)"),
         kObstaclePatternSpec);
  v.Field(o.count, {"count", "", Closed(0, kMaxObstacles),
                    "number of obstacles; 0 exactly when pattern is none"});
  v.Field(o.radius_m, {"radius_m", "m", Positive(), "safe radius (paper VII-D: 0.1)"});
  v.Field(o.speed_mps, {"speed_mps", "m/s", Positive(), "nominal speed"});
  v.Field(o.spawn_distance_m, {"spawn_distance_m", "m", Positive(),
                               "distance of the starts (spread: goals) from the origin"});
  v.Field(o.lateral_spread_m, {"lateral_spread_m", "m", Closed(0.0),
                               "opposite/side: starts spread over [-s, s] across the path"});
  v.Field(o.jitter_m,
          {"jitter_m", "m", Closed(0.0), "uniform random displacement of starts and goals"});
  v.Field(o.speed_jitter, {"speed_jitter",
                           "",
                           {0.0, 1.0, false, true},
                           "speed drawn uniformly in speed * [1 - j, 1 + j]"});
  v.Field(o.start_delay_s,
          {"start_delay_s", "s", Closed(0.0), "obstacles stand still for this long"});
  v.Field(o.spawn_clearance_m,
          {"spawn_clearance_m", "m", Closed(0.0),
           "a start closer than this to a robot's start disc is redrawn (at most 100 times)"});
}

template <ConfigOf<PatternChoice> S, typename V>
void VisitFields(S& p, V& v) {
  v.Enum(p.pattern, Plain("pattern", "an obstacle pattern the generator may draw"),
         kObstaclePatternSpec);
}

template <ConfigOf<ShapeChoice> S, typename V>
void VisitFields(S& c, V& v) {
  v.Enum(c.shape, Plain("shape", "a formation shape the variants may draw"), kFormationShapeSpec);
}

template <ConfigOf<ScenarioGeneratorConfig> S, typename V>
void VisitFields(S& g, V& v) {
  v.Field(g.enabled, Plain("enabled", "draw each episode's obstacles from the ranges below"));
  v.StructList(g.patterns,
               Plain("patterns", "patterns drawn uniformly per episode (not none)").Flow());
  v.Field(g.min_obstacles, {"min_obstacles", "", Closed(1, kMaxObstacles),
                            "fewest moving obstacles of an episode"});
  v.Field(g.max_obstacles, {"max_obstacles", "", Closed(1, kMaxObstacles),
                            "most moving obstacles of an episode (<= obstacles.count)"});
  v.Field(g.min_speed_mps,
          {"min_speed_mps", "m/s", Positive(), "lowest nominal obstacle speed of an episode"});
  v.Field(g.max_speed_mps,
          {"max_speed_mps", "m/s", Positive(), "highest nominal obstacle speed of an episode"});
  v.StructList(g.shapes,
               Plain("shapes", "scenario variants: formation shapes drawn uniformly").Flow());
  v.Field(g.min_robots,
          {"min_robots", "", Closed(1, kMaxGeneratedRobots), "scenario variants: fewest robots"});
  v.Field(g.max_robots,
          {"max_robots", "", Closed(1, kMaxGeneratedRobots), "scenario variants: most robots"});
  v.Field(g.min_spacing_m, {"min_spacing_m", "m", Positive(),
                            "scenario variants: smallest distance of neighbouring robots"});
  v.Field(g.max_spacing_m, {"max_spacing_m", "m", Positive(),
                            "scenario variants: largest distance of neighbouring robots"});
}

template <ConfigOf<StaticBoxConfig> S, typename V>
void VisitFields(S& b, V& v) {
  v.Field(b.center_m, {"center_m", "m", Finite(), "centre of the axis-aligned box"});
  v.Field(b.size_m, {"size_m", "m", Positive(), "full extents along x and y"});
}

template <ConfigOf<ScenarioConfig> S, typename V>
void VisitFields(S& s, V& v) {
  v.Field(s.name, Plain("name", "scenario name (logs and reports)").NonEmpty());
  v.Field(s.dt_s, {"dt_s", "s", Positive(), "tick length (paper VII-D: 0.2)"});
  v.Field(s.max_steps, {"max_steps", "ticks", Closed(1, kMaxSteps),
                        "ticks per episode before a timeout (paper VII-D: 500)"});
  v.Struct(s.arena, Plain("arena", "axis-aligned rectangular arena centred at the origin"));
  v.Field(s.goal_tolerance_m,
          {"goal_tolerance_m", "m", Positive(), "a robot is at its goal within this distance"});
  v.Field(s.near_miss_margin_m, {"near_miss_margin_m", "m", Positive(),
                                 "a clearance below this (and >= 0) is a near miss"});
  v.Struct(s.unicycle, Plain("unicycle", "speed and turn limits of every robot (Eq. 14-15)"));
  v.Struct(s.consensus, Plain("consensus", "gains of the consensus velocity (Eq. 13)"));
  v.Struct(s.reward, Plain("reward", "reward values reported by the world (Eq. 16)"));
  v.Struct(s.actions, Plain("actions", "discrete action set of the learned policy (Eq. 14)"));
  v.Struct(s.scripted, Plain("scripted", "parameters of the scripted avoidance policy"));
  v.Struct(s.orca, Plain("orca", "parameters of the ORCA policy and of the epistemic gate's ORCA "
                                 "fallback"));
  v.Struct(s.lookahead,
           Plain("lookahead", "parameters of the epistemic gate's lookahead fallback"));
  v.StructList(
      s.formations,
      Plain("formations", "formations: robots sharing a graph and a goal").NonEmpty().Required());
  v.Struct(s.obstacles, Plain("obstacles", "dynamic obstacles, generated per episode"));
  v.StructList(s.obstacle_mix, Plain("obstacle_mix",
                                     "optional: each episode's obstacles move as one of these, "
                                     "drawn uniformly (same count and radius_m as obstacles)"));
  v.StructList(
      s.static_boxes,
      Plain("static_boxes", "static axis-aligned box obstacles").Sizes(0, kMaxStaticBoxes).Flow());
  v.Struct(s.generator, Plain("generator", "optional: draw each episode's obstacles from ranges"));
}

}  // namespace swarm::core::config
