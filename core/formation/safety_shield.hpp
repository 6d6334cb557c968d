#pragma once
/// The safety shield of the learned policy (docs/results/formation.md, "Stage 4"): a veto on the
/// model's actions, in the manner of shielded reinforcement learning (Alshiekh et al., "Safe
/// Reinforcement Learning via Shielding", AAAI 2018) with a constant-velocity prediction in place
/// of their automaton.
///
/// Action a of the Eq. 14 action set is predicted to collide when the robot, driving the command
/// u_a = CombineCommands(consensus, correction_a) (it turns by u_a.dpsi at once, then keeps
/// heading and speed u_a.v), comes within margin_m of clearance of some other body of the
/// snapshot keeping its velocity, at a time in [0, horizon_s]:
///   t_a = min_j TimeToCollision(p_j - p_i, v_j - v_i(u_a), r_i + r_j + margin_m)  (control/)
///   vetoed(a) = t_a < horizon_s.
/// The shield keeps the model's choice unless it is vetoed; then it takes the action with the
/// highest value among those that are not vetoed and, if every action is, the one whose predicted
/// collision comes last (ties: the lower index). The model still ranks the actions; the shield
/// only removes some. Deterministic given its inputs.

#include <Eigen/Core>

#include "core/config/learning_config.hpp"
#include "core/control/unicycle.hpp"
#include "core/formation/action_set.hpp"
#include "core/formation/types.hpp"

namespace swarm::core::formation {

/// t_a of the file comment [s] for body `self` of the snapshot driving `command` (already
/// combined and clamped), against every other body (those whose id differs from self's);
/// +infinity if none ever comes within reach. The scripted rule (robot_agent/policy.hpp) uses it
/// too.
double PredictedCollisionTime(const WorldSnapshot& snapshot, const BodyState& self,
                              const control::UnicycleCommand& command, double margin_m);

struct ShieldChoice {
  int action{0};        ///< the action to take, in [0, |A|)
  bool vetoed{false};   ///< the model's choice was predicted to collide and was replaced
};

/// The action the shield lets robot robot_id take (file comment). values: the model's value of
/// each action (|A| x 1), chosen: the model's choice. With the shield disabled: {chosen, false}.
/// Throws std::invalid_argument if values has the wrong size, chosen is out of range, or robot_id
/// is not a body of the snapshot.
ShieldChoice ShieldAction(const config::SafetyShieldConfig& shield, const WorldSnapshot& snapshot,
                          int robot_id, const control::UnicycleLimits& limits,
                          const control::UnicycleCommand& consensus, const ActionSet& actions,
                          const Eigen::Ref<const Eigen::VectorXd>& values, int chosen);

}  // namespace swarm::core::formation
