#include "core/formation/threat_gate.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarm::core::formation {

double ClosestApproachClearance(const BodyState& robot, const BodyState& other, double horizon_s) {
  const Eigen::Vector2d d = other.p_m - robot.p_m;
  const Eigen::Vector2d w = other.v_mps - robot.v_mps;
  const double w2 = w.squaredNorm();
  const double t = w2 > 0.0 ? std::clamp(-d.dot(w) / w2, 0.0, horizon_s) : 0.0;
  return (d + t * w).norm() - robot.radius_m - other.radius_m;
}

bool AnyThreat(const config::ThreatGateConfig& gate, const WorldSnapshot& snapshot, int robot_id) {
  if (robot_id < 0 || robot_id >= static_cast<int>(snapshot.bodies.size())) {
    throw std::invalid_argument("AnyThreat: robot_id is not a body of the snapshot");
  }
  const BodyState& robot = snapshot.bodies[static_cast<std::size_t>(robot_id)];
  return std::any_of(snapshot.bodies.begin(), snapshot.bodies.end(), [&](const BodyState& b) {
    return b.id != robot_id &&
           ClosestApproachClearance(robot, b, gate.horizon_s) < gate.margin_m;
  });
}

}  // namespace swarm::core::formation
