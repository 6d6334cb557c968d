#pragma once
/// Unicycle kinematics with speed and turn limits, paper Eq. 14-15.
///
/// State [p, psi]: position p (world frame, m) and heading psi (rad, from +x, counter-clockwise).
/// A command u = [v, dpsi] is a forward speed v [m/s] in [0, v_max] and a heading change dpsi
/// [rad per step] in [-max_turn, max_turn]. One step of length dt (Eq. 15):
///   psi_t = wrap(psi_{t-1} + dpsi),   p_t = p_{t-1} + dt * v * [cos psi_t, sin psi_t],
/// i.e. the robot turns first and then drives along its new heading.

#include <Eigen/Core>

namespace swarm::core::control {

/// Limits. The turn limit is per step, as in the paper (0.2*pi rad per 0.2 s step, VII-D).
struct UnicycleLimits {
  double v_max_mps{0.5};                              ///< maximum forward speed [m/s], > 0
  double max_turn_rad{0.2 * 3.14159265358979323846};  ///< maximum |dpsi| per step [rad], > 0
};

struct UnicycleState {
  Eigen::Vector2d p_m{Eigen::Vector2d::Zero()};  ///< position, world frame [m]
  double psi_rad{0.0};                           ///< heading in (-pi, pi] [rad]
};

/// u = [v, dpsi] (Eq. 14). Also the shape of a policy correction a = [dv, dpsi].
struct UnicycleCommand {
  double v_mps{0.0};     ///< forward speed (or speed change for a correction) [m/s]
  double dpsi_rad{0.0};  ///< heading change for this step [rad]
};

/// Angle wrapped into (-pi, pi].
double WrapAngle(double angle_rad);

/// Clamp v to [0, v_max] and dpsi to [-max_turn, max_turn]. Non-finite fields become 0.
UnicycleCommand Clamp(const UnicycleLimits& limits, const UnicycleCommand& u);

/// Cartesian velocity -> u = [v, dpsi] (the construction Eq. 14 refers to). The robot turns
/// towards the direction of v_des by at most max_turn; its speed is |v_des| projected on the new
/// heading (cos of the remaining heading error, floored at 0), then clamped. A zero v_des gives
/// [0, 0].
UnicycleCommand CartesianToUnicycle(const UnicycleLimits& limits, double psi_rad,
                                    const Eigen::Vector2d& v_des_mps);

/// Eq. 14: the policy correction a = [dv, dpsi] added to the consensus command u = [v, dpsi],
/// then clamped (DESIGN.md §6).
UnicycleCommand CombineCommands(const UnicycleLimits& limits, const UnicycleCommand& consensus,
                                const UnicycleCommand& correction);

/// The correction a = command - consensus [m/s, rad] that a policy answers when it wants the robot
/// to drive `command` (within the limits): CombineCommands(limits, consensus, a) gives it back.
UnicycleCommand CorrectionFor(const UnicycleCommand& consensus, const UnicycleCommand& command);

/// Eq. 15: one step of length dt_s > 0 with the command clamped to the limits first.
void StepUnicycle(const UnicycleLimits& limits, const UnicycleCommand& u, double dt_s,
                  UnicycleState* state);

/// World-frame velocity [m/s] of a unicycle driving at speed v along heading psi.
Eigen::Vector2d HeadingVelocity(double psi_rad, double v_mps);

}  // namespace swarm::core::control
