#pragma once
/// The policy seam of a robot agent (Eq. 14): given the world snapshot and the consensus command
/// u = [v, dpsi], a policy returns a correction a = [dv, dpsi] that the agent adds to u before
/// clamping. A closed set of variants (STYLE.md principle 10); the next issue adds the learned
/// BNL-IDS policy as a third alternative.

#include <Eigen/Core>
#include <cstdint>
#include <variant>

#include "core/config/run_config.hpp"
#include "core/config/scenario_config.hpp"
#include "core/control/unicycle.hpp"
#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"
#include "core/math/rng.hpp"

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
};

/// `consensus`: no correction.
struct ConsensusPolicy {
  PolicyDecision Decide(const PolicyInput& input, core::math::Rng& rng);
};

/// `scripted`: a hand-written avoidance rule in the style of RVO2's sampled velocities. Every
/// other body is extrapolated at its current velocity; a command whose velocity leads to a
/// clearance below margin_m within horizon_s has a time to collision t_c. If the consensus
/// command has none, the correction is zero. Otherwise the agent tries a fixed grid of commands
/// (5 speeds in [0, v_max] x 9 heading changes in [-max_turn, max_turn], plus the consensus one)
/// and takes the one minimising |v - v_pref| + safety_weight_m / t_c (v_pref: the Eq. 13 velocity
/// limited to v_max); the correction is that command minus the consensus command. Deterministic.
struct ScriptedPolicy {
  core::config::ScriptedPolicyConfig config;
  PolicyDecision Decide(const PolicyInput& input, core::math::Rng& rng);
};

using Policy = std::variant<ConsensusPolicy, ScriptedPolicy>;

/// The policy named by `kind`, configured from the scenario.
Policy MakePolicy(core::config::PolicyKind kind, const core::config::ScenarioConfig& scenario);

/// Dispatches to the active alternative.
PolicyDecision Decide(Policy& policy, const PolicyInput& input, core::math::Rng& rng);

}  // namespace swarm::robot_agent
