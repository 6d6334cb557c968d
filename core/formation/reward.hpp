#pragma once
/// Eq. 16 reward, with the collision condition of DESIGN.md §6 (||p_i - p_j|| < r_i + r_j).

#include <Eigen/Core>

#include "core/config/scenario_config.hpp"

namespace swarm::core::formation {

/// True iff two discs overlap: ||p_i - p_j|| < r_i + r_j.
bool DiscsOverlap(const Eigen::Vector2d& p_i, double r_i, const Eigen::Vector2d& p_j, double r_j);

/// Surface clearance of two discs, ||p_i - p_j|| - r_i - r_j [m] (negative when overlapping).
double DiscClearance(const Eigen::Vector2d& p_i, double r_i, const Eigen::Vector2d& p_j,
                     double r_j);

/// Eq. 16 for one robot and one step: `collision` if it collided, else `goal` on the step it
/// first arrives at its goal, else `step` while it has not arrived, else 0 (arrived before).
double StepReward(const config::RewardConfig& reward, bool collided, bool arrived_now,
                  bool arrived_before);

}  // namespace swarm::core::formation
