#include "core/control/unicycle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarm::core::control {

double WrapAngle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * std::numbers::pi);  // in [-pi, pi]
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

UnicycleCommand Clamp(const UnicycleLimits& limits, const UnicycleCommand& u) {
  UnicycleCommand out;
  out.v_mps = std::isfinite(u.v_mps) ? std::clamp(u.v_mps, 0.0, limits.v_max_mps) : 0.0;
  out.dpsi_rad = std::isfinite(u.dpsi_rad)
                     ? std::clamp(u.dpsi_rad, -limits.max_turn_rad, limits.max_turn_rad)
                     : 0.0;
  return out;
}

UnicycleCommand CartesianToUnicycle(const UnicycleLimits& limits, double psi_rad,
                                    const Eigen::Vector2d& v_des_mps) {
  const double speed = v_des_mps.norm();
  if (!(speed > 0.0)) return {};
  const double error = WrapAngle(std::atan2(v_des_mps.y(), v_des_mps.x()) - psi_rad);
  UnicycleCommand u;
  u.dpsi_rad = std::clamp(error, -limits.max_turn_rad, limits.max_turn_rad);
  // Drive only the part of v_des along the heading after the turn: no driving away from the
  // desired direction while the robot is still turning round.
  u.v_mps = speed * std::max(0.0, std::cos(error - u.dpsi_rad));
  return Clamp(limits, u);
}

UnicycleCommand CombineCommands(const UnicycleLimits& limits, const UnicycleCommand& consensus,
                                const UnicycleCommand& correction) {
  return Clamp(limits,
               {consensus.v_mps + correction.v_mps, consensus.dpsi_rad + correction.dpsi_rad});
}

UnicycleCommand CorrectionFor(const UnicycleCommand& consensus, const UnicycleCommand& command) {
  return {command.v_mps - consensus.v_mps, command.dpsi_rad - consensus.dpsi_rad};
}

void StepUnicycle(const UnicycleLimits& limits, const UnicycleCommand& u, double dt_s,
                  UnicycleState* state) {
  const UnicycleCommand c = Clamp(limits, u);
  state->psi_rad = WrapAngle(state->psi_rad + c.dpsi_rad);
  state->p_m += dt_s * HeadingVelocity(state->psi_rad, c.v_mps);
}

Eigen::Vector2d HeadingVelocity(double psi_rad, double v_mps) {
  return {v_mps * std::cos(psi_rad), v_mps * std::sin(psi_rad)};
}

}  // namespace swarm::core::control
