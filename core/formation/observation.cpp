#include "core/formation/observation.hpp"

#include <stdexcept>

namespace swarm::core::formation {

int ObservationSize(int body_count) { return kOwnStateSize + kOtherStateSize * (body_count - 1); }

Eigen::VectorXd BuildObservation(const ScenarioLayout& layout, double v_max_mps,
                                 const WorldSnapshot& snapshot, int robot_id) {
  if (robot_id < 0 || robot_id >= layout.robot_count) {
    throw std::invalid_argument("BuildObservation: robot_id is not a formation robot");
  }
  const int bodies = layout.BodyCount();
  if (static_cast<int>(snapshot.bodies.size()) != bodies) {
    throw std::invalid_argument("BuildObservation: snapshot has the wrong number of bodies");
  }
  Eigen::VectorXd obs(ObservationSize(bodies));
  const BodyState& self = snapshot.bodies[robot_id];
  const RobotLayout& rl = layout.robots[robot_id];
  obs.head<kOwnStateSize>() << self.p_m.x(), self.p_m.y(), self.v_mps.x(), self.v_mps.y(),
      self.radius_m, rl.goal_m.x(), rl.goal_m.y(), v_max_mps, self.heading_rad;
  int at = kOwnStateSize;
  for (const BodyState& b : snapshot.bodies) {
    if (b.id == robot_id) continue;
    obs.segment<kOtherStateSize>(at) << b.p_m.x(), b.p_m.y(), b.v_mps.x(), b.v_mps.y(), b.radius_m;
    at += kOtherStateSize;
  }
  return obs;
}

}  // namespace swarm::core::formation
