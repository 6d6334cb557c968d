#include "core/formation/observation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace swarm::core::formation {

int ObservationSize(const ObservationConfig& config) {
  return kOwnStateSize + kOtherStateSize * config.max_bodies;
}

void BuildObservation(const ObservationConfig& config, const ScenarioLayout& layout,
                      double v_max_mps, const WorldSnapshot& snapshot, int robot_id,
                      const control::UnicycleCommand& consensus, Eigen::VectorXf* obs) {
  if (robot_id < 0 || robot_id >= layout.robot_count) {
    throw std::invalid_argument("BuildObservation: robot_id is not a formation robot");
  }
  if (static_cast<int>(snapshot.bodies.size()) != layout.BodyCount()) {
    throw std::invalid_argument("BuildObservation: snapshot has the wrong number of bodies");
  }
  const BodyState& self = snapshot.bodies[static_cast<std::size_t>(robot_id)];
  const double c = std::cos(self.heading_rad);
  const double s = std::sin(self.heading_rad);
  // World -> robot frame: rotate by -psi.
  auto to_robot = [c, s](const Eigen::Vector2d& w) {
    return Eigen::Vector2d(c * w.x() + s * w.y(), -s * w.x() + c * w.y());
  };
  const Eigen::Vector2d goal = to_robot(layout.robots[static_cast<std::size_t>(robot_id)].goal_m -
                                        self.p_m);
  const double speed = self.v_mps.norm();
  obs->resize(ObservationSize(config));
  obs->head<kOwnStateSize>() << static_cast<float>(self.p_m.x()), static_cast<float>(self.p_m.y()),
      static_cast<float>(c), static_cast<float>(s), static_cast<float>(speed),
      static_cast<float>(self.radius_m), static_cast<float>(v_max_mps),
      static_cast<float>(goal.x()), static_cast<float>(goal.y()),
      static_cast<float>(consensus.v_mps), static_cast<float>(consensus.dpsi_rad);

  // The k nearest other bodies, nearest first (ties by id: the sort is stable over id order).
  std::vector<std::pair<double, int>> order;
  order.reserve(snapshot.bodies.size());
  for (const BodyState& b : snapshot.bodies) {
    if (b.id != robot_id) order.emplace_back((b.p_m - self.p_m).squaredNorm(), b.id);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  int at = kOwnStateSize;
  for (int k = 0; k < config.max_bodies; ++k, at += kOtherStateSize) {
    if (k >= static_cast<int>(order.size())) {
      const float clearance = static_cast<float>(config.sensing_range_m - self.radius_m);
      obs->segment<kOtherStateSize>(at) << static_cast<float>(-config.sensing_range_m), 0.0f,
          0.0f, 0.0f, 0.0f, clearance, 0.0f, clearance, 1.0f, 0.0f;
      continue;
    }
    const BodyState& b = snapshot.bodies[static_cast<std::size_t>(order[k].second)];
    const Eigen::Vector2d d = to_robot(b.p_m - self.p_m);
    const Eigen::Vector2d w = to_robot(b.v_mps - self.v_mps);
    const double reach = self.radius_m + b.radius_m;
    const double clearance = std::sqrt(order[k].first) - reach;
    // Closest approach of d + w t over t in [0, horizon].
    const double w2 = w.squaredNorm();
    const double t_cpa = w2 > 0.0 ? std::clamp(-d.dot(w) / w2, 0.0, config.horizon_s) : 0.0;
    const double c_cpa = (d + t_cpa * w).norm() - reach;
    const double h = b.heading_rad - self.heading_rad;
    obs->segment<kOtherStateSize>(at) << static_cast<float>(d.x()), static_cast<float>(d.y()),
        static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(b.radius_m),
        static_cast<float>(clearance), static_cast<float>(t_cpa), static_cast<float>(c_cpa),
        static_cast<float>(std::cos(h)), static_cast<float>(std::sin(h));
  }
}

}  // namespace swarm::core::formation
