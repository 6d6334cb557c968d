#pragma once
/// The safety shield of the learned policy (docs/results/formation.md, "Stage 4"): a veto on the
/// model's actions, in the manner of shielded reinforcement learning (Alshiekh et al., "Safe
/// Reinforcement Learning via Shielding", AAAI 2018) with a constant-velocity prediction in place
/// of their automaton.
///
/// Action a of the Eq. 14 action set is predicted to collide when the robot, driving the command
/// u_a = CombineCommands(consensus, correction_a) (it turns by u_a.dpsi at once, then keeps
/// heading and speed u_a.v), comes within margin_m of clearance of some other body of the
/// snapshot at a time in [0, horizon_s], each body moving as the forecast says (BodyForecast):
///   t_a = min_j TimeToCollision(p_j - p_i, v_j - v_i(u_a), r_i + r_j + margin_m)  (control/)
///   vetoed(a) = t_a < horizon_s, or some command a teammate may take this tick brings it within
///               the same reach before the tick ends (t < tick_s).
/// Without a forecast every body keeps its current velocity (the shield of the shipped policy).
/// With one (ForecastBodies, issue 20) a teammate (another formation robot) is predicted with the
/// command it will send this tick absent a correction, its consensus command u_j (Eq. 13-14 of
/// its in-neighbours' states in the same snapshot, which the agents exchange: exactly what its
/// agent computes in lockstep), and for the first tick with every command it may send,
/// CombineCommands(u_j, correction_c) over the action set: two teammates turning into each other
/// in the same tick are caught. Obstacles keep their velocity.
/// The shield keeps the model's choice unless it is vetoed; then it takes the action with the
/// highest value among those that are not vetoed and, if every action is, the one whose predicted
/// collision comes last (ties: the lower index). The model still ranks the actions; the shield
/// only removes some. Deterministic given its inputs.

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "core/config/learning_config.hpp"
#include "core/config/scenario_config.hpp"
#include "core/control/unicycle.hpp"
#include "core/formation/action_set.hpp"
#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"

namespace swarm::core::formation {

/// How the other bodies are predicted to move (file comment), by body id.
struct BodyForecast {
  std::vector<Eigen::Vector2d> v_mps;  ///< velocity held over the horizon [m/s]
  /// Velocities the body may take during the first tick [m/s] (empty: none but v_mps).
  std::vector<std::vector<Eigen::Vector2d>> tick_v_mps;
  double tick_s{0.0};  ///< length of that first tick [s]
};

/// The forecast for robot `self_id` at `snapshot` (file comment): teammates at their consensus
/// command and, for the first tick (scenario.dt_s), at each of their possible commands; every
/// other body at its current velocity. Throws std::invalid_argument if the snapshot does not
/// match the layout.
BodyForecast ForecastBodies(const config::ScenarioConfig& scenario, const ScenarioLayout& layout,
                            const WorldSnapshot& snapshot, int self_id, const ActionSet& actions);

/// t_a of the file comment [s] for body `self` of the snapshot driving `command` (already
/// combined and clamped), against every other body (those whose id differs from self's), each at
/// its current velocity; +infinity if none ever comes within reach. The scripted rule
/// (robot_agent/policy.hpp) uses it too.
double PredictedCollisionTime(const WorldSnapshot& snapshot, const BodyState& self,
                              const control::UnicycleCommand& command, double margin_m);

/// The same with the bodies moving as `forecast` says over the horizon; a command that some body
/// may meet within forecast.tick_s (its tick velocities) returns that contact time.
double PredictedCollisionTime(const WorldSnapshot& snapshot, const BodyState& self,
                              const control::UnicycleCommand& command, double margin_m,
                              const BodyForecast& forecast);

struct ShieldChoice {
  int action{0};        ///< the action to take, in [0, |A|)
  bool vetoed{false};   ///< the model's choice was predicted to collide and was replaced
  /// t_a of the model's choice [s] (file comment): below the horizon iff vetoed; +infinity with
  /// the shield disabled.
  double chosen_collision_s{std::numeric_limits<double>::infinity()};
};

/// The action the shield lets robot robot_id take (file comment). values: the model's value of
/// each action (|A| x 1), chosen: the model's choice; forecast: nullptr for current velocities.
/// With the shield disabled: {chosen, false}. Throws std::invalid_argument if values has the wrong
/// size, chosen is out of range, or robot_id is not a body of the snapshot.
ShieldChoice ShieldAction(const config::SafetyShieldConfig& shield, const WorldSnapshot& snapshot,
                          int robot_id, const control::UnicycleLimits& limits,
                          const control::UnicycleCommand& consensus, const ActionSet& actions,
                          const Eigen::Ref<const Eigen::VectorXd>& values, int chosen,
                          const BodyForecast* forecast = nullptr);

/// The shield's most conservative action (the epistemic gate's fallback, robot_agent/
/// learned_policy.hpp): the one whose predicted collision (shield horizon and margin, the
/// forecast as above) comes last, ties broken by the lower commanded speed, then the smaller
/// heading change, then the lower index. It ignores the model's values. Throws as ShieldAction.
int ConservativeAction(const config::SafetyShieldConfig& shield, const WorldSnapshot& snapshot,
                       int robot_id, const control::UnicycleLimits& limits,
                       const control::UnicycleCommand& consensus, const ActionSet& actions,
                       const BodyForecast* forecast = nullptr);

}  // namespace swarm::core::formation
