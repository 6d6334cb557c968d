#include "core/formation/threat_gate.hpp"

#include <algorithm>
#include <cmath>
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
    if (b.id == robot_id) return false;
    const bool standing = gate.moving_only && b.v_mps.squaredNorm() == 0.0;
    return ClosestApproachClearance(robot, b, standing ? 0.0 : gate.horizon_s) < gate.margin_m;
  });
}

ThreatGate::ThreatGate(const config::ThreatGateConfig& config, double dt_s)
    : config_(config),
      hold_ticks_(dt_s > 0.0 ? static_cast<int>(std::ceil(config.hold_s / dt_s - 1e-9)) : 0) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("ThreatGate: dt_s must be > 0");
}

bool ThreatGate::Open(const WorldSnapshot& snapshot, int robot_id) {
  if (!config_.enabled) return true;
  if (snapshot.episode != episode_) {
    episode_ = snapshot.episode;
    any_threat_ = false;
  }
  if (AnyThreat(config_, snapshot, robot_id)) {
    any_threat_ = true;
    last_threat_tick_ = snapshot.tick;
    return true;
  }
  return any_threat_ && snapshot.tick - last_threat_tick_ <= hold_ticks_;
}

}  // namespace swarm::core::formation
