#pragma once
/// What every policy of robot_agent/policy.hpp sees and answers (Eq. 14).

#include <Eigen/Core>
#include <cstdint>
#include <limits>

#include "core/config/scenario_config.hpp"
#include "core/control/unicycle.hpp"
#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"

namespace swarm::robot_agent {

/// Everything a policy may look at for one decision of robot `robot_id` at snapshot k.
struct PolicyInput {
  const core::formation::WorldSnapshot& snapshot;
  const core::formation::ScenarioLayout& layout;
  const core::config::ScenarioConfig& scenario;
  int robot_id;
  /// Eq. 13 velocity [m/s] before conversion, and the consensus command u it converts to.
  Eigen::Vector2d consensus_velocity_mps;
  core::control::UnicycleCommand consensus;
};

/// A policy's answer: the correction a = [dv, dpsi] (added to u, Eq. 14) and bookkeeping.
struct PolicyDecision {
  core::control::UnicycleCommand correction;  ///< [dv [m/s], dpsi [rad]]
  int action_index{-1};                       ///< discrete action chosen, -1 if none
  std::uint32_t policy_version{0};
  /// zeta of the chosen action (core/formation/types.hpp Command::zeta), NaN if none.
  double zeta{std::numeric_limits<double>::quiet_NaN()};
  /// The decision's exploration record (core/formation/types.hpp Command::explored and after).
  int explored{-1};
  double rho2{std::numeric_limits<double>::quiet_NaN()};
  double noise_variance{std::numeric_limits<double>::quiet_NaN()};
  double ratio{std::numeric_limits<double>::quiet_NaN()};
  /// The epistemic gate (learned_policy.hpp): 1 closed (handed over), 0 open, -1 not judged.
  int epistemic_gate{-1};
};

}  // namespace swarm::robot_agent
