#include "core/formation/reward.hpp"

namespace swarm::core::formation {

bool DiscsOverlap(const Eigen::Vector2d& p_i, double r_i, const Eigen::Vector2d& p_j, double r_j) {
  const double r = r_i + r_j;
  return (p_i - p_j).squaredNorm() < r * r;
}

double DiscClearance(const Eigen::Vector2d& p_i, double r_i, const Eigen::Vector2d& p_j,
                     double r_j) {
  return (p_i - p_j).norm() - r_i - r_j;
}

double StepReward(const config::RewardConfig& reward, bool collided, bool arrived_now,
                  bool arrived_before) {
  // Eq. 16 with DESIGN.md §6's reading of the collision case; a robot that has already arrived
  // is terminal for the learner and earns nothing more.
  if (collided) return reward.collision;
  if (arrived_now) return reward.goal;
  if (arrived_before) return 0.0;
  return reward.step;
}

}  // namespace swarm::core::formation
