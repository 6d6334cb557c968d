#pragma once
/// Configuration of the learned formation policy (paper §VI, §VII-D) and of its central learner:
/// observation, network, learner schedule, exploration, checkpoints. YAML section `learning`;
/// every field's key, unit, range and meaning are declared once in learning_schema.hpp.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/config/config_issue.hpp"
#include "core/learning/mdp_exploration_defaults.hpp"
#include "core/math/bayes_linreg.hpp"

namespace swarm::core::config {

/// When new model versions reach the agents.
enum class LearningMode {
  /// Only at episode boundaries: the learner trains on complete episodes in a fixed order and
  /// every agent waits for the version of its episode, so a run is reproducible and equals its
  /// in-process twin byte for byte.
  kSync,
  /// The learner trains continuously on whatever has arrived and agents switch to a new
  /// version whenever one arrives: maximum throughput, not reproducible.
  kAsync,
};
std::optional<LearningMode> LearningModeFromName(std::string_view name);
std::string_view LearningModeName(LearningMode mode);

/// One model for every formation robot, or one per robot (as the paper: "an independent BNL
/// model for each robot", §VII-D).
enum class ModelSharing { kShared, kPerRobot };
std::optional<ModelSharing> ModelSharingFromName(std::string_view name);
std::string_view ModelSharingName(ModelSharing sharing);

/// The threat gate of the learned policy (core/formation/threat_gate.hpp): the learned correction
/// only while some body comes within margin_m of clearance within horizon_s, the zero correction
/// (the consensus command) otherwise. Off by default. A checkpoint records the gate it was trained
/// with (learner/checkpoint.hpp) and is evaluated with it.
struct ThreatGateConfig {
  bool enabled{false};
  double horizon_s{3.0};  ///< look-ahead of the closest approach [s]
  double margin_m{0.3};   ///< clearance below which a body is a threat [m]
  double hold_s{0.0};     ///< the gate stays open this long after the last threat [s]
  bool moving_only{false};  ///< a standing body is a threat only once within margin_m
  bool operator==(const ThreatGateConfig&) const = default;
};

/// The safety shield of the learned policy (core/formation/safety_shield.hpp): an action whose
/// command, the other bodies keeping their velocities, would bring the robot within margin_m of
/// clearance of some body within horizon_s is vetoed, and the best-valued action that would not
/// is taken instead. Off by default. A checkpoint records the shield it was trained with
/// (learner/checkpoint.hpp) and is evaluated with it.
struct SafetyShieldConfig {
  bool enabled{false};
  double horizon_s{1.0};  ///< look-ahead of the predicted collision [s]
  double margin_m{0.05};  ///< clearance wanted beyond the sum of the radii [m]
  bool operator==(const SafetyShieldConfig&) const = default;
};

/// Training only: the safety shield applies to training episode e with a probability falling
/// linearly from 1 at from_episode to 0 at to_episode, decided per episode
/// (core/formation/shield_anneal.hpp). Off by default (the shield applies to every episode).
/// Needs the shield; episodes are counted from the run's start (a resumed run included).
struct ShieldAnnealConfig {
  bool enabled{false};
  int from_episode{0};  ///< the last episode the shield surely applies to
  int to_episode{1};    ///< the first episode it no longer applies to, > from_episode
  bool operator==(const ShieldAnnealConfig&) const = default;
};

/// Whom the epistemic gate hands a robot over to.
enum class EpistemicFallback {
  kOrca,          ///< the ORCA rule (robot_agent/orca_policy.hpp)
  kConservative,  ///< the safety shield's most conservative action (core/formation/safety_shield.hpp)
  kLookahead,     ///< the lookahead planner (core/formation/lookahead_planner.hpp, scenario.lookahead)
};
std::optional<EpistemicFallback> EpistemicFallbackFromName(std::string_view name);
std::string_view EpistemicFallbackName(EpistemicFallback fallback);

/// The epistemic safety gate of a frozen learned policy (issue 20; robot_agent/learned_policy.hpp):
/// when zeta (the square root of the Eq. 7 epistemic variance) of the action the policy would
/// take is above zeta_threshold, the robot hands that tick over to `fallback`. Off by default.
/// The threshold is calibrated on the training distribution (`swarm calibrate-gate`) and stored
/// in the policy checkpoint (learner/checkpoint.hpp), which `swarm eval` adopts. Evaluation only:
/// a training run ignores it (it learns from its own actions).
struct EpistemicGateConfig {
  bool enabled{false};
  double zeta_threshold{1.0};  ///< hand over when zeta > this, >= 0
  EpistemicFallback fallback{EpistemicFallback::kLookahead};
  bool operator==(const EpistemicGateConfig&) const = default;
};

struct LearningConfig {
  LearningMode mode{LearningMode::kSync};
  ModelSharing sharing{ModelSharing::kShared};
  // Observation (core/formation/observation.hpp).
  int observation_bodies{7};
  double sensing_range_m{10.0};
  double observation_horizon_s{3.0};
  // Network (paper §VII-D: 64 hidden units) and C51 head.
  std::vector<int> hidden_sizes{64, 64};
  int atoms{51};
  double v_min{-2.0};
  double v_max{2.0};
  // Learner.
  double discount{0.99};
  int n_step{3};
  int batch_size{512};  // paper §VII-D
  int replay_capacity{100000};
  double lr_start{1e-3};  // paper §VII-D: 1e-3 -> 1e-5
  double lr_end{1e-5};
  std::int64_t lr_decay_steps{100000};
  double max_grad_norm{10.0};
  double prior_lambda{1.0};
  double prior_a0{6.0};
  double prior_b0{6.0};
  int refit_samples{10000};
  int refit_threads{2};  ///< the learner's posterior refit over this many threads (same result)
  int learning_starts{2000};
  double train_steps_per_transition{0.25};
  int publish_every_episodes{1};
  // Training reward (the world keeps reporting Eq. 16 as configured in scenario.reward).
  double collision_reward{-1.0};
  double correction_cost{0.002};
  double formation_cost{0.0};
  double proximity_cost{0.0};
  double proximity_margin_m{0.3};
  // When the learned correction applies at all.
  ThreatGateConfig threat_gate;
  // Which of the model's actions may be taken.
  SafetyShieldConfig safety_shield;
  /// Training with the shield ("shielding with punishment", Alshiekh et al. 2018): each vetoed
  /// action a at observation x also yields the one-step transition (x, a, collision_reward,
  /// terminal), so the model's value of a learns what the shield knows. Needs the shield.
  bool veto_counterfactuals{false};
  /// A veto yields its counterfactual only when the vetoed action's predicted contact
  /// (core/formation/safety_shield.hpp, t_a) comes within this time [s]: a contact later than
  /// the next decision may still be avoided by it, so "ends in a collision" overstates its cost.
  /// The default keeps every veto's.
  double veto_counterfactual_within_s{1e6};
  /// Training: the shield annealed off over the episodes (ShieldAnnealConfig).
  ShieldAnnealConfig shield_anneal;
  // When a frozen policy hands over to a safe controller.
  EpistemicGateConfig epistemic_gate;
  // Exploration (the MDP defaults of core/learning/mdp_exploration_defaults.hpp).
  double ids_lambda{learning::kMdpIdsLambda};
  double ids_regret_exponent{learning::kMdpIdsRegretExponent};
  math::PosteriorScale ids_scale{learning::kMdpIdsScale};
  double ids_intrinsic_floor{0.25};
  int thompson_resample_interval{learning::kMdpThompsonInterval};
  math::PosteriorScale thompson_scale{learning::kMdpThompsonScale};
  double epsilon_start{1.0};
  double epsilon_end{0.05};
  std::int64_t epsilon_anneal_transitions{50000};
  bool local_posterior_updates{true};
  // Runtime.
  int experience_batch{64};
  int checkpoint_every_episodes{50};
  double sync_timeout_s{120.0};
  int async_publish_every_steps{200};
};

/// All problems, paths "learning.*": the schema's ranges, then the cross-field rules.
ConfigIssues Validate(const LearningConfig& config);

}  // namespace swarm::core::config
