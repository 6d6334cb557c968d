#include "core/config/scenario_config.hpp"

#include <cmath>
#include <string>

namespace swarm::core::config {
namespace {

std::string Index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// Small helpers so every check reads as one line: field, condition, message.
class Checker {
 public:
  explicit Checker(ConfigIssues* issues) : issues_(issues) {}
  void Require(bool ok, const std::string& field, const std::string& message) {
    if (!ok) issues_->push_back({field, message});
  }
  void Positive(double x, const std::string& field) {
    Require(std::isfinite(x) && x > 0.0, field, "must be > 0");
  }
  void NonNegative(double x, const std::string& field) {
    Require(std::isfinite(x) && x >= 0.0, field, "must be >= 0");
  }
  void Finite(double x, const std::string& field) {
    Require(std::isfinite(x), field, "must be finite");
  }
  void FiniteVec(const Eigen::Vector2d& v, const std::string& field) {
    Require(v.allFinite(), field, "must be finite");
  }

 private:
  ConfigIssues* issues_;
};

void ValidateFormation(const FormationConfig& f, const std::string& path, Checker& check,
                       ConfigIssues* issues) {
  check.FiniteVec(f.start_m, path + ".start_m");
  check.FiniteVec(f.goal_m, path + ".goal_m");
  check.Finite(f.start_heading_rad, path + ".start_heading_rad");
  check.NonNegative(f.start_jitter_m, path + ".start_jitter_m");
  check.Require(!f.robots.empty(), path + ".robots", "must list at least one robot");
  for (std::size_t r = 0; r < f.robots.size(); ++r) {
    const std::string rp = Index(path + ".robots", r);
    check.FiniteVec(f.robots[r].offset_m, rp + ".offset_m");
    check.Positive(f.robots[r].radius_m, rp + ".radius_m");
  }
  if (f.robots.empty()) return;
  const int n = static_cast<int>(f.robots.size());
  if (f.topology != control::Topology::kCustom) {
    check.Require(f.adjacency.empty(), path + ".adjacency",
                  "must be empty unless topology is custom");
    return;
  }
  // Custom adjacency: shape, entries, then the spanning-tree condition of §III-A.
  const std::size_t before = issues->size();
  check.Require(static_cast<int>(f.adjacency.size()) == n, path + ".adjacency",
                "must have one row per robot (" + std::to_string(n) + ")");
  for (std::size_t i = 0; i < f.adjacency.size(); ++i) {
    const std::string row = Index(path + ".adjacency", i);
    check.Require(static_cast<int>(f.adjacency[i].size()) == n, row,
                  "must have one entry per robot (" + std::to_string(n) + ")");
    for (std::size_t j = 0; j < f.adjacency[i].size(); ++j) {
      const double a = f.adjacency[i][j];
      check.NonNegative(a, Index(row, j));
      if (i == j) check.Require(a == 0.0, Index(row, j), "diagonal must be 0");
    }
  }
  if (issues->size() != before) return;
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) a(i, j) = f.adjacency[i][j];
  }
  check.Require(control::Graph(a).HasSpanningTree(), path + ".adjacency",
                "graph has no directed spanning tree (formation cannot be reached)");
}

void ValidateObstacles(const ObstaclesConfig& o, const std::string& op, Checker& check) {
  check.Require(o.count >= 0 && o.count <= kMaxObstacles, op + "count",
                "must be in 0.." + std::to_string(kMaxObstacles));
  if (o.pattern == ObstaclePattern::kNone) {
    check.Require(o.count == 0, op + "count", "must be 0 when pattern is none");
  } else {
    check.Require(o.count > 0, op + "count", "must be > 0 when a pattern is set");
  }
  check.Positive(o.radius_m, op + "radius_m");
  check.Positive(o.speed_mps, op + "speed_mps");
  check.Positive(o.spawn_distance_m, op + "spawn_distance_m");
  check.NonNegative(o.lateral_spread_m, op + "lateral_spread_m");
  check.NonNegative(o.jitter_m, op + "jitter_m");
  check.Require(std::isfinite(o.speed_jitter) && o.speed_jitter >= 0.0 && o.speed_jitter < 1.0,
                op + "speed_jitter", "must be in [0, 1)");
  check.NonNegative(o.start_delay_s, op + "start_delay_s");
}

}  // namespace

std::optional<ObstaclePattern> ObstaclePatternFromName(std::string_view name) {
  if (name == "none") return ObstaclePattern::kNone;
  if (name == "opposite") return ObstaclePattern::kOpposite;
  if (name == "side") return ObstaclePattern::kSide;
  if (name == "spread") return ObstaclePattern::kSpread;
  if (name == "random_crossing") return ObstaclePattern::kRandomCrossing;
  return std::nullopt;
}

std::string_view ObstaclePatternName(ObstaclePattern pattern) {
  switch (pattern) {
    case ObstaclePattern::kNone:
      return "none";
    case ObstaclePattern::kOpposite:
      return "opposite";
    case ObstaclePattern::kSide:
      return "side";
    case ObstaclePattern::kSpread:
      return "spread";
    case ObstaclePattern::kRandomCrossing:
      return "random_crossing";
  }
  return "none";
}

int RobotCount(const ScenarioConfig& scenario) {
  int n = 0;
  for (const FormationConfig& f : scenario.formations) n += static_cast<int>(f.robots.size());
  return n;
}

ConfigIssues Validate(const ScenarioConfig& s, const std::string& prefix) {
  ConfigIssues issues;
  Checker check(&issues);
  const std::string& p = prefix;
  check.Require(!s.name.empty(), p + "name", "must not be empty");
  check.Positive(s.dt_s, p + "dt_s");
  check.Require(s.max_steps > 0 && s.max_steps <= kMaxSteps, p + "max_steps",
                "must be in 1.." + std::to_string(kMaxSteps));
  check.Positive(s.arena.width_m, p + "arena.width_m");
  check.Positive(s.arena.height_m, p + "arena.height_m");
  check.Positive(s.goal_tolerance_m, p + "goal_tolerance_m");
  check.Positive(s.near_miss_margin_m, p + "near_miss_margin_m");
  check.Positive(s.unicycle.v_max_mps, p + "unicycle.v_max_mps");
  check.Positive(s.unicycle.max_turn_rad, p + "unicycle.max_turn_rad");
  check.Require(
      std::isfinite(s.consensus.alpha) && s.consensus.alpha > 0.0 && s.consensus.alpha <= 1.0,
      p + "consensus.alpha", "must be in (0, 1]");
  check.NonNegative(s.consensus.beta, p + "consensus.beta");
  check.Positive(s.consensus.gamma, p + "consensus.gamma");
  check.Finite(s.reward.goal, p + "reward.goal");
  check.Finite(s.reward.collision, p + "reward.collision");
  check.Finite(s.reward.step, p + "reward.step");
  check.Require(!s.actions.speed_deltas_mps.empty(), p + "actions.speed_deltas_mps",
                "must not be empty");
  check.Require(!s.actions.heading_deltas_rad.empty(), p + "actions.heading_deltas_rad",
                "must not be empty");
  for (std::size_t i = 0; i < s.actions.speed_deltas_mps.size(); ++i) {
    check.Finite(s.actions.speed_deltas_mps[i], Index(p + "actions.speed_deltas_mps", i));
  }
  for (std::size_t i = 0; i < s.actions.heading_deltas_rad.size(); ++i) {
    check.Finite(s.actions.heading_deltas_rad[i], Index(p + "actions.heading_deltas_rad", i));
  }
  check.Positive(s.scripted.horizon_s, p + "scripted.horizon_s");
  check.NonNegative(s.scripted.margin_m, p + "scripted.margin_m");
  check.Positive(s.scripted.safety_weight_m, p + "scripted.safety_weight_m");

  check.Require(!s.formations.empty(), p + "formations", "must list at least one formation");
  for (std::size_t f = 0; f < s.formations.size(); ++f) {
    ValidateFormation(s.formations[f], Index(p + "formations", f), check, &issues);
  }

  ValidateObstacles(s.obstacles, p + "obstacles.", check);
  for (std::size_t i = 0; i < s.obstacle_mix.size(); ++i) {
    const ObstaclesConfig& m = s.obstacle_mix[i];
    const std::string mp = Index(p + "obstacle_mix", i) + ".";
    ValidateObstacles(m, mp, check);
    check.Require(m.count == s.obstacles.count, mp + "count",
                  "must equal obstacles.count (" + std::to_string(s.obstacles.count) + ")");
    check.Require(m.radius_m == s.obstacles.radius_m, mp + "radius_m",
                  "must equal obstacles.radius_m");
  }

  check.Require(s.static_boxes.size() <= kMaxStaticBoxes, p + "static_boxes",
                "at most " + std::to_string(kMaxStaticBoxes) + " boxes");
  for (std::size_t b = 0; b < s.static_boxes.size(); ++b) {
    const std::string bp = Index(p + "static_boxes", b);
    check.FiniteVec(s.static_boxes[b].center_m, bp + ".center_m");
    check.Require(
        s.static_boxes[b].size_m.allFinite() && (s.static_boxes[b].size_m.array() > 0.0).all(),
        bp + ".size_m", "must be > 0");
  }
  return issues;
}

}  // namespace swarm::core::config
