#include "core/config/scenario_config.hpp"

#include <string>

#include "core/config/field_check.hpp"
#include "core/config/scenario_schema.hpp"

namespace swarm::core::config {
namespace {

std::string Index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

bool HasIssueUnder(const ConfigIssues& issues, const std::string& path) {
  for (const ConfigIssue& i : issues) {
    if (i.field.rfind(path, 0) == 0) return true;
  }
  return false;
}

// The cross-field rules of a formation (ranges come from the schema): the adjacency is empty
// for named topologies; a custom one is n x n with a zero diagonal and a directed spanning tree
// (paper III-A).
void ValidateFormation(const FormationConfig& f, const std::string& path, ConfigIssues* issues) {
  auto require = [issues](bool ok, const std::string& field, const std::string& message) {
    if (!ok) issues->push_back({field, message});
  };
  if (f.robots.empty()) return;
  const int n = static_cast<int>(f.robots.size());
  const std::string ap = path + ".adjacency";
  if (f.topology != control::Topology::kCustom) {
    require(f.adjacency.empty(), ap, "must be empty unless topology is custom");
    return;
  }
  const bool entries_ok = !HasIssueUnder(*issues, ap);
  require(static_cast<int>(f.adjacency.size()) == n, ap,
          "must have one row per robot (" + std::to_string(n) + ")");
  bool shape_ok = static_cast<int>(f.adjacency.size()) == n;
  for (std::size_t i = 0; i < f.adjacency.size(); ++i) {
    const std::string row = Index(ap, i);
    const bool row_ok = static_cast<int>(f.adjacency[i].size()) == n;
    require(row_ok, row, "must have one entry per robot (" + std::to_string(n) + ")");
    shape_ok = shape_ok && row_ok;
    if (i < f.adjacency[i].size()) {
      require(f.adjacency[i][i] == 0.0, Index(row, i), "diagonal must be 0");
      shape_ok = shape_ok && f.adjacency[i][i] == 0.0;
    }
  }
  if (!entries_ok || !shape_ok) return;
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) a(i, j) = f.adjacency[i][j];
  }
  require(control::Graph(a).HasSpanningTree(), ap,
          "graph has no directed spanning tree (formation cannot be reached)");
}

// Pattern none exactly when there are no obstacles.
void ValidateObstacles(const ObstaclesConfig& o, const std::string& op, ConfigIssues* issues) {
  if (o.pattern == ObstaclePattern::kNone && o.count != 0) {
    issues->push_back({op + "count", "must be 0 when pattern is none"});
  }
  if (o.pattern != ObstaclePattern::kNone && o.count <= 0) {
    issues->push_back({op + "count", "must be > 0 when a pattern is set"});
  }
}

// The generator's cross-field rules: ranges ordered, enough obstacle bodies, no mix beside it.
void ValidateGenerator(const ScenarioConfig& s, const std::string& gp, ConfigIssues* issues) {
  const ScenarioGeneratorConfig& g = s.generator;
  auto require = [issues](bool ok, const std::string& field, const std::string& message) {
    if (!ok) issues->push_back({field, message});
  };
  require(g.min_obstacles <= g.max_obstacles, gp + "max_obstacles", "must be >= min_obstacles");
  require(g.min_speed_mps <= g.max_speed_mps, gp + "max_speed_mps", "must be >= min_speed_mps");
  require(g.min_robots <= g.max_robots, gp + "max_robots", "must be >= min_robots");
  require(g.min_spacing_m <= g.max_spacing_m, gp + "max_spacing_m", "must be >= min_spacing_m");
  if (!g.enabled) return;
  require(!g.patterns.empty(), gp + "patterns", "must not be empty when enabled");
  for (std::size_t i = 0; i < g.patterns.size(); ++i) {
    require(g.patterns[i].pattern != ObstaclePattern::kNone, Index(gp + "patterns", i) + ".pattern",
            "must not be none (min_obstacles >= 1 moving obstacles are drawn)");
  }
  require(g.max_obstacles <= s.obstacles.count, gp + "max_obstacles",
          "must be <= obstacles.count (" + std::to_string(s.obstacles.count) +
              ", the obstacle bodies of the run)");
  require(s.obstacle_mix.empty(), gp + "enabled", "excludes obstacle_mix (use patterns)");
}

}  // namespace

std::optional<ObstaclePattern> ObstaclePatternFromName(std::string_view name) {
  if (name == "none") return ObstaclePattern::kNone;
  if (name == "opposite") return ObstaclePattern::kOpposite;
  if (name == "side") return ObstaclePattern::kSide;
  if (name == "spread") return ObstaclePattern::kSpread;
  if (name == "random_crossing") return ObstaclePattern::kRandomCrossing;
  if (name == "static") return ObstaclePattern::kStatic;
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
    case ObstaclePattern::kStatic:
      return "static";
  }
  return "none";
}

std::optional<FormationShape> FormationShapeFromName(std::string_view name) {
  if (name == "square") return FormationShape::kSquare;
  if (name == "line") return FormationShape::kLine;
  if (name == "triangle") return FormationShape::kTriangle;
  return std::nullopt;
}

std::string_view FormationShapeName(FormationShape shape) {
  switch (shape) {
    case FormationShape::kSquare:
      return "square";
    case FormationShape::kLine:
      return "line";
    case FormationShape::kTriangle:
      return "triangle";
  }
  return "square";
}

int RobotCount(const ScenarioConfig& scenario) {
  int n = 0;
  for (const FormationConfig& f : scenario.formations) n += static_cast<int>(f.robots.size());
  return n;
}

ConfigIssues Validate(const ScenarioConfig& s, const std::string& prefix) {
  ConfigIssues issues = CheckFields(s, prefix);
  for (std::size_t f = 0; f < s.formations.size(); ++f) {
    ValidateFormation(s.formations[f], Index(prefix + "formations", f), &issues);
  }
  ValidateObstacles(s.obstacles, prefix + "obstacles.", &issues);
  for (std::size_t i = 0; i < s.obstacle_mix.size(); ++i) {
    const ObstaclesConfig& m = s.obstacle_mix[i];
    const std::string mp = Index(prefix + "obstacle_mix", i) + ".";
    ValidateObstacles(m, mp, &issues);
    if (m.count != s.obstacles.count) {
      issues.push_back(
          {mp + "count", "must equal obstacles.count (" + std::to_string(s.obstacles.count) + ")"});
    }
    if (m.radius_m != s.obstacles.radius_m) {
      issues.push_back({mp + "radius_m", "must equal obstacles.radius_m"});
    }
  }
  ValidateGenerator(s, prefix + "generator.", &issues);
  return issues;
}

}  // namespace swarm::core::config
