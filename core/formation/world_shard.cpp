#include "core/formation/world_shard.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace swarm::core::formation {

bool ReadsFormationShardOnly(config::PolicyKind kind) {
  switch (kind) {
    case config::PolicyKind::kConsensus:
      return true;
    case config::PolicyKind::kScripted:
    case config::PolicyKind::kOrca:
    case config::PolicyKind::kBnlIds:
    case config::PolicyKind::kBnlTs:
    case config::PolicyKind::kDqn:
      return false;
  }
  return false;
}

bool ShardsWorldState(const config::RunConfig& config) {
  return ReadsFormationShardOnly(config.run.policy) && config.deployment.robots_per_process > 1;
}

std::vector<int> FormationShard(const ScenarioLayout& layout, int first_robot, int robot_count) {
  if (robot_count < 1 || first_robot < 0 || first_robot + robot_count > layout.robot_count) {
    throw std::invalid_argument("FormationShard: robots " + std::to_string(first_robot) + " .. " +
                                std::to_string(first_robot + robot_count - 1) +
                                " are not all in the layout (" +
                                std::to_string(layout.robot_count) + " robots)");
  }
  std::vector<int> ids;
  for (int id = first_robot; id < first_robot + robot_count; ++id) {
    ids.push_back(id);
    for (const InNeighbour& n : layout.robots[static_cast<std::size_t>(id)].in_neighbours) {
      ids.push_back(n.robot_id);
    }
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

BodyState BodyOutsideShard(const ScenarioLayout& layout, int id) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  BodyState b;
  b.id = id;
  b.kind = id < layout.robot_count ? BodyKind::kRobot : BodyKind::kObstacle;
  b.p_m = Eigen::Vector2d(kNaN, kNaN);
  b.v_mps = Eigen::Vector2d(kNaN, kNaN);
  b.heading_rad = kNaN;
  b.radius_m = kNaN;
  return b;
}

RobotStatus RobotOutsideShard(int id) {
  RobotStatus r;
  r.id = id;
  r.reward = std::numeric_limits<double>::quiet_NaN();
  return r;
}

}  // namespace swarm::core::formation
