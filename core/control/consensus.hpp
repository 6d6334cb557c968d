#pragma once
/// Consensus-based formation velocity, paper Eq. 13 (with Eq. 1's normaliser as an option).
///
///   v_i = alpha * s_i * sum_j a_ij [v_j - gamma (p_i - p_j - d_ij)] + beta (p_ig - p_i)
///
/// with s_i = 1 / eta_i (Eq. 1, eta_i = sum_j a_ij) when `normalize_by_degree`, else s_i = 1 (Eq.
/// 13 as printed). d_ij = p_id - p_jd is the desired displacement from robot j to robot i. All
/// quantities are in the world frame: p [m], v [m/s].
///
/// Discrete-time use (dt per tick): v_j is the neighbour's velocity at the same tick k. With the
/// velocity feed-forward the common mode is v(k+1) = alpha v(k) + beta (g - p), so alpha < 1 damps
/// it; dt * alpha * gamma and dt * beta below 1 avoid overshoot.

#include <Eigen/Core>
#include <span>

namespace swarm::core::control {

/// Gains of Eq. 13. Valid: alpha in (0, 1], beta >= 0, gamma > 0.
struct ConsensusGains {
  double alpha{0.5};               ///< weight of the neighbour term [-]
  double beta{0.5};                ///< goal attraction [1/s]
  double gamma{1.0};               ///< formation-error gain [1/s]
  bool normalize_by_degree{true};  ///< divide the neighbour sum by eta_i (Eq. 1)
};

/// One in-neighbour j of robot i as Eq. 13 sees it.
struct NeighbourTerm {
  Eigen::Vector2d p_m{Eigen::Vector2d::Zero()};    ///< p_j, world frame [m]
  Eigen::Vector2d v_mps{Eigen::Vector2d::Zero()};  ///< v_j, world frame [m/s]
  Eigen::Vector2d d_m{Eigen::Vector2d::Zero()};    ///< d_ij = p_id - p_jd [m]
  double a{1.0};                                   ///< a_ij > 0
};

/// Eq. 13 for robot i at position p_i [m] with goal p_ig [m]. Neighbours with a <= 0 contribute
/// nothing; with no neighbours (or zero total weight) only the goal term remains.
/// Returns the desired Cartesian velocity [m/s] (not yet limited).
Eigen::Vector2d FormationVelocity(const ConsensusGains& gains, const Eigen::Vector2d& p_i,
                                  const Eigen::Vector2d& goal_i,
                                  std::span<const NeighbourTerm> neighbours);

}  // namespace swarm::core::control
