#pragma once
/// Time to collision of two discs moving at constant velocities, the closed form shared by the
/// scripted avoidance rule (robot_agent/policy.hpp) and the learned policy's safety shield
/// (core/formation/safety_shield.hpp).

#include <Eigen/Core>

namespace swarm::core::control {

/// Earliest t >= 0 [s] with ||rel + w t|| <= reach, where rel = p_j - p_i [m] is the other
/// body's position relative to this one, w = v_j - v_i [m/s] its relative velocity and reach
/// [m] the sum of the radii plus any wanted clearance. +infinity if that never happens, or if the
/// two are already within reach and separating (or keeping their distance); 0 if they are within
/// reach and closing.
double TimeToCollision(const Eigen::Vector2d& rel, const Eigen::Vector2d& w, double reach);

}  // namespace swarm::core::control
