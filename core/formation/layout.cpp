#include "core/formation/layout.hpp"

#include <stdexcept>
#include <string>

namespace swarm::core::formation {
namespace {

control::Graph FormationGraph(const config::FormationConfig& f) {
  const int n = static_cast<int>(f.robots.size());
  if (f.topology != control::Topology::kCustom) return control::Graph::FromTopology(f.topology, n);
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) a(i, j) = f.adjacency[i][j];
  }
  return control::Graph(a);
}

}  // namespace

ScenarioLayout BuildLayout(const config::ScenarioConfig& scenario) {
  const config::ConfigIssues issues = config::Validate(scenario);
  if (!issues.empty()) {
    std::string message = "invalid scenario:";
    for (const config::ConfigIssue& issue : issues) {
      message.append(" ").append(config::ToString(issue)).append(";");
    }
    throw std::invalid_argument(message);
  }
  ScenarioLayout layout;
  layout.obstacle_count = scenario.obstacles.count;
  int next_id = 0;
  for (std::size_t fi = 0; fi < scenario.formations.size(); ++fi) {
    const config::FormationConfig& f = scenario.formations[fi];
    FormationLayout fl{{}, FormationGraph(f)};
    const int first = next_id;
    for (std::size_t r = 0; r < f.robots.size(); ++r) {
      RobotLayout rl;
      rl.id = next_id++;
      rl.formation = static_cast<int>(fi);
      rl.local = static_cast<int>(r);
      rl.offset_m = f.robots[r].offset_m;
      rl.radius_m = f.robots[r].radius_m;
      rl.goal_m = f.goal_m + f.robots[r].offset_m;
      fl.robot_ids.push_back(rl.id);
      layout.robots.push_back(rl);
    }
    for (std::size_t r = 0; r < f.robots.size(); ++r) {
      RobotLayout& rl = layout.robots[first + r];
      for (int j : fl.graph.InNeighbours(static_cast<int>(r))) {
        // d_ij = p_id - p_jd: the offsets, since both share the formation point.
        rl.in_neighbours.push_back({first + j, fl.graph.Weight(static_cast<int>(r), j),
                                    rl.offset_m - f.robots[j].offset_m});
      }
    }
    layout.formations.push_back(std::move(fl));
  }
  layout.robot_count = next_id;
  return layout;
}

}  // namespace swarm::core::formation
