#pragma once
/// Observation of robot i (paper §VI-A), input of the learned policy:
///   [ own full state s_i = (p_x, p_y, v_x, v_y, r, p_gx, p_gy, v_max, psi)          (9)
///     observable state (p_x, p_y, v_x, v_y, r) of every other body, ascending id   (5 each) ]
/// so its size is 9 + 5 (n + m - 1). World frame, SI units.

#include <Eigen/Core>

#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"

namespace swarm::core::formation {

inline constexpr int kOwnStateSize = 9;
inline constexpr int kOtherStateSize = 5;

/// 9 + 5 * (body_count - 1).
int ObservationSize(int body_count);

/// Observation of robot `robot_id` from snapshot k. Throws std::invalid_argument if robot_id is
/// not a formation robot of the layout or the snapshot does not match the layout.
Eigen::VectorXd BuildObservation(const ScenarioLayout& layout, double v_max_mps,
                                 const WorldSnapshot& snapshot, int robot_id);

}  // namespace swarm::core::formation
