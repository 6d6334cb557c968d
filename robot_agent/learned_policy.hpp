#pragma once
/// The learned correction policy of a robot agent (paper §VI-C, §VI-D): the observation of
/// core/formation/observation.hpp, a QActor over the discrete action set of
/// core/formation/action_set.hpp (each action a correction [dv, dpsi] added to the consensus
/// command, Eq. 14), and the bookkeeping that turns consecutive world snapshots into transitions
/// for the central learner.
///
/// Transitions: the decision at snapshot k waits for snapshot k+1 of the same episode, which
/// carries the Eq. 16 reward of that step; it is terminal when the robot collided or reached its
/// goal at k+1 (an episode ended by a timeout or by another robot's collision is not terminal for
/// this robot: its value still bootstraps). Once the robot has arrived it keeps the neutral
/// correction and records nothing more until the next episode.
///
/// Posterior updates: the outbox carries one-step transitions, and the learner turns each
/// robot's stream into n-step ones (learning.n_step, learning.discount) before it stores and
/// refits on them. With learning.local_posterior_updates the actor absorbs exactly those n-step
/// transitions by rank-one updates (core/learning/q_actor.hpp): its own NStepAccumulator over
/// the same stream, flushed at the episode's end (EndEpisode, or the next episode's first
/// decision when the final snapshot was missed), as the learner flushes at the last batch.
///
/// Training reward: Eq. 16, except that a collision earns learning.collision_reward instead of
/// the scenario's (-0.25 in the paper), every step costs learning.correction_cost times the
/// size of the correction taken, |dv| / max|dv| and |dpsi| / max|dpsi| averaged (so the neutral
/// action costs nothing), learning.formation_cost per metre of the robot's formation error after
/// the step, and up to learning.proximity_cost when the robot comes closer than
/// learning.proximity_margin_m to any body (linear in the missing clearance; the paper's text
/// asks to "penalize each robot for getting too close or colliding"). Both are departures from the paper, measured in
/// docs/results/formation.md: with -0.25, crashing at once is worth more than a long episode of
/// -0.01 steps, and a DQN learned exactly that; without the correction cost nothing asks the
/// policy to leave the formation to the consensus controller when nothing is in the way.
///
/// Threat gate (learning.threat_gate, core/formation/threat_gate.hpp), the same in training and
/// evaluation: while no body is a threat the robot takes the zero correction (the consensus
/// command) without asking the model. Such a step is still recorded as a transition with the
/// zero correction's action index (a valid off-policy transition, so n-step returns stay
/// contiguous, and the learner learns the value of the states the gate leaves to consensus), and
/// it updates the posterior like any transition (the learner's posterior refit uses the same
/// replay), but it is not an exploration decision: IDS, Thompson or epsilon-greedy only choose
/// while the gate is open.
///
/// Safety shield (learning.safety_shield, core/formation/safety_shield.hpp), the same in training
/// and evaluation: when the model's choice is predicted to collide within the shield's horizon,
/// the robot takes the best-valued action that is not. The transition records the action taken,
/// so the learner learns the values of the shielded behaviour. With learning.veto_counterfactuals
/// a training policy also records, for each veto, the counterfactual (x, a_vetoed,
/// learning.collision_reward, terminal) (TakeCounterfactuals; "shielding with punishment",
/// Alshiekh et al. 2018): the vetoed action never runs, so without it the model never learns its
/// consequence and relies on the shield for it (docs/results/formation.md). With
/// learning.veto_counterfactual_within_s only vetoes whose predicted contact comes that soon
/// yield one. With learning.shield_anneal a training policy applies the shield only in the
/// episodes core/formation/shield_anneal.hpp draws (the rest run unshielded, so the model meets
/// the states the shield kept it out of); frozen policies always apply it as configured.
///
/// Epistemic gate (learning.epistemic_gate, issue 20), frozen policies only: once the shield has
/// chosen, if zeta of the action to take is above the gate's zeta_threshold the robot hands this
/// tick over to the gate's fallback: the ORCA rule (orca_policy.hpp, with scenario.orca), the
/// lookahead planner (core/formation/lookahead_planner.hpp, with scenario.lookahead) or the
/// shield's most conservative action (core/formation/safety_shield.hpp ConservativeAction). The
/// decision keeps that zeta and records the gate (PolicyDecision::epistemic_gate, decisions.csv).
/// A model without posteriors (DQN, zeta NaN) is never gated.
///
/// A frozen policy (evaluation) acts greedily on the posterior means (C51 means for DQN) and
/// neither records transitions nor updates its posteriors.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/formation/action_set.hpp"
#include "core/formation/observation.hpp"
#include "core/formation/safety_shield.hpp"
#include "core/formation/threat_gate.hpp"
#include "core/learning/n_step.hpp"
#include "core/learning/q_actor.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "core/learning/transition.hpp"
#include "core/math/rng.hpp"
#include "robot_agent/orca_policy.hpp"
#include "robot_agent/policy_io.hpp"

namespace swarm::robot_agent {

/// What a policy's decisions looked like, for diagnostics.
struct LearnedPolicyStats {
  std::uint64_t decisions{0};
  std::uint64_t transitions{0};
  std::uint64_t dropped_transitions{0};  ///< decisions whose next snapshot never came
  std::uint64_t neutral_without_model{0};  ///< decisions before any model was installed
  std::uint64_t gate_closed{0};  ///< steps the threat gate left to the consensus command
  std::uint64_t shield_vetoes{0};  ///< decisions the safety shield replaced
  std::uint64_t counterfactuals{0};  ///< counterfactual transitions of vetoed actions recorded
  std::uint64_t epistemic_handovers{0};  ///< decisions the epistemic gate handed over
};

class LearnedPolicy {
 public:
  /// kind must be a learned PolicyKind (std::invalid_argument otherwise). frozen: evaluation.
  LearnedPolicy(const core::config::RunConfig& config, core::config::PolicyKind kind, bool frozen);

  /// Installs a model (std::invalid_argument if it does not fit the observation or action set).
  void Install(const core::learning::QPolicySnapshot& snapshot);
  bool HasModel() const { return actor_.HasModel(); }
  std::uint32_t Version() const { return actor_.Version(); }

  /// Completes the pending transition from this snapshot (if it is the next tick of the same
  /// episode) and chooses the correction. Without a model the correction is neutral.
  PolicyDecision Decide(const PolicyInput& input, core::math::Rng& rng);

  /// The episode's final snapshot (no decision): completes the pending transition.
  void EndEpisode(const PolicyInput& final_input);

  /// Moves out the transitions recorded since the last call, in time order.
  std::vector<core::learning::Transition> TakeExperience();
  /// Moves out the counterfactual transitions of vetoed actions since the last call (file
  /// comment), in time order; always empty without learning.veto_counterfactuals.
  std::vector<core::learning::Transition> TakeCounterfactuals();

  /// Rank-one updates of the installed model's posteriors with n-step transitions, in order (if
  /// local updates are on). A resumed agent absorbs those it had absorbed into the same model
  /// version before the interruption (learner::ActorUpdates), so it holds the posterior it had.
  void Absorb(const std::vector<core::learning::Transition>& n_step_transitions);

  const LearnedPolicyStats& Stats() const { return stats_; }
  const core::learning::QActor& Actor() const { return actor_; }

 private:
  // Closes the pending transition with snapshot `input` (if it follows it).
  void Complete(const PolicyInput& input);
  // Ends the n-step stream (episode end) and absorbs its last windows.
  void FlushNStep();
  // Records the counterfactual of the vetoed action at the current observation (file comment).
  void RecordCounterfactual(int vetoed_action);

  // The epistemic gate is closed: the fallback's correction replaces *d's (file comment).
  void HandOver(const PolicyInput& input, const core::formation::BodyForecast& forecast,
                core::math::Rng& rng, PolicyDecision* d);
  // Size of a correction in [0, 1] (training reward, file comment).
  double CorrectionSize(int action) const;
  // 1 - min clearance / margin, clamped to [0, 1]: 0 when every body is at least the margin away,
  // 1 at contact.
  double Proximity(const core::formation::WorldSnapshot& s, int robot_id) const;
  // Mean over the in-neighbours j of ||(p_i - p_j) - d_ij|| [m] at snapshot s.
  static double FormationError(const core::formation::ScenarioLayout& layout,
                               const core::formation::WorldSnapshot& s, int robot_id);

  core::formation::ObservationConfig observation_;
  core::formation::ActionSet actions_;
  double max_dv_mps_{0.0};
  double max_dpsi_rad_{0.0};
  double collision_reward_;
  double correction_cost_;
  double formation_cost_;
  double proximity_cost_;
  double proximity_margin_m_;
  core::formation::ThreatGate threat_gate_;
  core::config::SafetyShieldConfig safety_shield_;
  core::config::EpistemicGateConfig epistemic_gate_;
  OrcaPolicy orca_;
  double v_max_mps_;
  bool frozen_;
  bool veto_counterfactuals_;
  double veto_counterfactual_within_s_;
  core::config::ShieldAnnealConfig shield_anneal_;  ///< disabled for frozen policies
  std::uint64_t seed_;  ///< the run's seed (the anneal's per-episode draw)
  bool shield_applies_{true};  ///< this episode applies the shield (shield_anneal_)
  bool local_updates_;
  core::learning::QActor actor_;
  /// The learner's n-step windows of this robot's stream (learner/learner.hpp), for the rank-one
  /// updates; ready_ holds the windows the last Push or Flush completed.
  core::learning::NStepAccumulator n_step_;
  std::vector<core::learning::Transition> ready_;
  std::optional<core::learning::Transition> pending_;
  int pending_episode_{-1};
  int pending_tick_{-1};
  int episode_{-1};
  std::vector<core::learning::Transition> outbox_;
  std::vector<core::learning::Transition> counterfactuals_;
  LearnedPolicyStats stats_;
  Eigen::VectorXf obs_;
};

}  // namespace swarm::robot_agent
