#pragma once
/// Observation of formation robot i, the input of the learned policy (paper §VI-A), expressed in
/// the robot's own frame (x forward along its heading psi, y to its left):
///
///   own block (kOwnStateSize = 11):
///     p_x, p_y          position, WORLD frame [m] (the arena walls are fixed in that frame)
///     cos psi, sin psi  heading, relating the world frame to the robot frame
///     v                 forward speed [m/s] (a unicycle's velocity is (v, 0) in its own frame)
///     r                 safe radius [m]
///     v_max             speed limit [m/s]
///     g_x, g_y          goal relative to the robot, robot frame [m]
///     u_v, u_dpsi       the consensus command u = [v, dpsi] (Eq. 13-14) that the policy's
///                       correction is added to [m/s], [rad per step]
///   then one block (kOtherStateSize = 10) per other body, the k = max_bodies nearest by centre
///   distance (ties by id), nearest first:
///     d_x, d_y          its position relative to the robot, robot frame [m]
///     w_x, w_y          its velocity relative to the robot, robot frame [m/s]
///     r_j               its radius [m]
///     c                 surface clearance ||d|| - r - r_j [m]
///     t_cpa             time of closest approach if both keep their velocities,
///                       argmin_t ||d + w t|| clipped to [0, horizon_s] [s]
///     c_cpa             the clearance at t_cpa [m]
///     cos h, sin h      its heading relative to the robot's, h = psi_j - psi (a standing body
///                       faces where it will go: the scripted obstacles face along their path)
///   Missing bodies (fewer than k others) are padded with a still body of radius 0 at
///   distance sensing_range_m straight behind the robot.
///
/// Paper §VI-A lists the own full state (p, v, r, p_g, v_max, psi) and every other body's
/// (p, v, r) in the world frame; the robot frame, the clearance, the consensus command and the
/// k nearest (instead of all n + m - 1 bodies in id order), the closest-approach pair and the
/// relative heading are this project's choices, so the same policy applies to any robot of any
/// scenario, and the one quantity avoidance hinges on (how close a body will come, and when) is
/// one input instead of a product the network must learn (docs/architecture.md).

#include <Eigen/Core>

#include "core/control/unicycle.hpp"
#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"

namespace swarm::core::formation {

inline constexpr int kOwnStateSize = 11;
inline constexpr int kOtherStateSize = 10;

/// How many neighbours the observation holds and how missing ones are padded.
struct ObservationConfig {
  int max_bodies{7};             ///< k >= 1 (Fig. 7: all 7 other bodies)
  double sensing_range_m{10.0};  ///< distance of padding bodies, > 0
  double horizon_s{3.0};         ///< look-ahead of the closest-approach pair, > 0
};

/// kOwnStateSize + kOtherStateSize * max_bodies.
int ObservationSize(const ObservationConfig& config);

/// Observation of robot `robot_id` at snapshot k, given the consensus command u it will correct.
/// Written into *obs (resized). Throws std::invalid_argument if robot_id is not a formation robot
/// of the layout or the snapshot does not match the layout.
void BuildObservation(const ObservationConfig& config, const ScenarioLayout& layout,
                      double v_max_mps, const WorldSnapshot& snapshot, int robot_id,
                      const control::UnicycleCommand& consensus, Eigen::VectorXf* obs);

}  // namespace swarm::core::formation
