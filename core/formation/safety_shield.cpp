#include "core/formation/safety_shield.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/control/time_to_collision.hpp"

namespace swarm::core::formation {

double PredictedCollisionTime(const WorldSnapshot& snapshot, const BodyState& self,
                              const control::UnicycleCommand& command, double margin_m) {
  const Eigen::Vector2d v =
      control::HeadingVelocity(self.heading_rad + command.dpsi_rad, command.v_mps);
  double t = std::numeric_limits<double>::infinity();
  for (const BodyState& b : snapshot.bodies) {
    if (b.id == self.id) continue;
    t = std::min(t, control::TimeToCollision(b.p_m - self.p_m, b.v_mps - v,
                                             self.radius_m + b.radius_m + margin_m));
  }
  return t;
}

ShieldChoice ShieldAction(const config::SafetyShieldConfig& shield, const WorldSnapshot& snapshot,
                          int robot_id, const control::UnicycleLimits& limits,
                          const control::UnicycleCommand& consensus, const ActionSet& actions,
                          const Eigen::Ref<const Eigen::VectorXd>& values, int chosen) {
  const int n = actions.Size();
  if (values.size() != n) throw std::invalid_argument("ShieldAction: one value per action");
  if (chosen < 0 || chosen >= n) throw std::invalid_argument("ShieldAction: choice out of range");
  if (!shield.enabled) return {chosen, false};
  const auto self = std::find_if(snapshot.bodies.begin(), snapshot.bodies.end(),
                                 [&](const BodyState& b) { return b.id == robot_id; });
  if (self == snapshot.bodies.end()) {
    throw std::invalid_argument("ShieldAction: robot is not a body of the snapshot");
  }
  auto collision_time = [&](int a) {
    return PredictedCollisionTime(
        snapshot, *self, control::CombineCommands(limits, consensus, actions.Correction(a)),
        shield.margin_m);
  };
  if (collision_time(chosen) >= shield.horizon_s) return {chosen, false};
  int best_safe = -1;
  int latest = 0;
  double latest_t = -1.0;
  for (int a = 0; a < n; ++a) {
    const double t = collision_time(a);
    if (t >= shield.horizon_s && (best_safe < 0 || values[a] > values[best_safe])) best_safe = a;
    if (t > latest_t) {
      latest_t = t;
      latest = a;
    }
  }
  return {best_safe >= 0 ? best_safe : latest, true};
}

}  // namespace swarm::core::formation
