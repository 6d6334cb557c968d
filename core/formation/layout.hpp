#pragma once
/// The fixed structure of a scenario, derived once from its config: global robot ids, each
/// robot's formation, communication graph, in-neighbours (global ids), weights a_ij and desired
/// displacements d_ij. Identical in every process.

#include <Eigen/Core>
#include <vector>

#include "core/config/scenario_config.hpp"
#include "core/control/graph.hpp"

namespace swarm::core::formation {

/// An in-neighbour j of robot i: global id, a_ij and d_ij = offset_i - offset_j [m].
struct InNeighbour {
  int robot_id{0};
  double a{1.0};
  Eigen::Vector2d d_m{Eigen::Vector2d::Zero()};
};

struct RobotLayout {
  int id{0};         ///< global robot id (= body id)
  int formation{0};  ///< index into ScenarioConfig::formations
  int local{0};      ///< index inside its formation
  Eigen::Vector2d offset_m{Eigen::Vector2d::Zero()};
  double radius_m{0.1};
  Eigen::Vector2d goal_m{Eigen::Vector2d::Zero()};  ///< formation goal + offset
  std::vector<InNeighbour> in_neighbours;           ///< ascending robot id
};

struct FormationLayout {
  std::vector<int> robot_ids;  ///< global ids, ascending
  control::Graph graph;        ///< on local indices
};

struct ScenarioLayout {
  int robot_count{0};                       ///< n
  int obstacle_count{0};                    ///< m
  std::vector<RobotLayout> robots;          ///< by global id
  std::vector<FormationLayout> formations;  ///< in config order
  /// n + m
  int BodyCount() const { return robot_count + obstacle_count; }
};

/// Builds the layout. Throws std::invalid_argument if the scenario does not validate.
ScenarioLayout BuildLayout(const config::ScenarioConfig& scenario);

}  // namespace swarm::core::formation
