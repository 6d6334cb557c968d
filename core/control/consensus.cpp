#include "core/control/consensus.hpp"

namespace swarm::core::control {

Eigen::Vector2d FormationVelocity(const ConsensusGains& gains, const Eigen::Vector2d& p_i,
                                  const Eigen::Vector2d& goal_i,
                                  std::span<const NeighbourTerm> neighbours) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double eta = 0.0;
  for (const NeighbourTerm& n : neighbours) {
    if (!(n.a > 0.0)) continue;
    // Eq. 13: a_ij [v_j - gamma (p_i - p_j - d_ij)].
    sum += n.a * (n.v_mps - gains.gamma * (p_i - n.p_m - n.d_m));
    eta += n.a;
  }
  Eigen::Vector2d v = gains.beta * (goal_i - p_i);
  if (eta > 0.0) {
    const double scale = gains.normalize_by_degree ? gains.alpha / eta : gains.alpha;
    v += scale * sum;
  }
  return v;
}

}  // namespace swarm::core::control
