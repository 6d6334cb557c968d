#pragma once
/// The schema of LearningConfig (YAML section `learning`): every field declared
/// once with key, unit, range and meaning (core/config/field_info.hpp says how
/// it is used). Cross-field rules (v_min < v_max, lr_end <= lr_start,
/// epsilon_end <= epsilon_start) stay in Validate (learning_config.cpp).

#include "core/config/field_info.hpp"
#include "core/config/learning_config.hpp"
#include "core/config/scenario_schema.hpp"

namespace swarm::core::config {

inline constexpr LearningMode kLearningModes[] = {LearningMode::kSync, LearningMode::kAsync};
inline constexpr EnumSpec<LearningMode> kLearningModeSpec{LearningModeFromName, LearningModeName,
                                                          kLearningModes};
inline constexpr math::PosteriorScale kPosteriorScales[] = {math::PosteriorScale::kUnit,
                                                           math::PosteriorScale::kNoiseScaled};
inline constexpr EnumSpec<math::PosteriorScale> kPosteriorScaleSpec{
    math::PosteriorScaleFromName, math::PosteriorScaleName, kPosteriorScales};
inline constexpr ModelSharing kModelSharings[] = {ModelSharing::kShared, ModelSharing::kPerRobot};
inline constexpr EnumSpec<ModelSharing> kModelSharingSpec{ModelSharingFromName, ModelSharingName,
                                                          kModelSharings};

template <ConfigOf<ThreatGateConfig> S, typename V>
void VisitFields(S& g, V& v) {
  v.Field(g.enabled, Plain("enabled",
                           "apply the learned correction only while a body is a threat; the "
                           "consensus command (zero correction) otherwise"));
  v.Field(g.horizon_s, {"horizon_s", "s", Positive(1e6),
                        "threat gate: look-ahead of the closest approach of each body"});
  v.Field(g.margin_m, {"margin_m", "m", Closed(0, 1e3),
                       "threat gate: a body whose clearance at closest approach is below this is "
                       "a threat"});
  v.Field(g.hold_s, {"hold_s", "s", Closed(0, 1e6),
                     "threat gate: stays open this long after the last tick with a threat"});
  v.Field(g.moving_only, Plain("moving_only",
                               "threat gate: a standing body (speed 0) is a threat only once "
                               "within margin_m, not for its closest approach"));
}

template <ConfigOf<SafetyShieldConfig> S, typename V>
void VisitFields(S& g, V& v) {
  v.Field(g.enabled, Plain("enabled",
                           "veto the model's actions predicted to collide within horizon_s and "
                           "take the best-valued one that is not"));
  v.Field(g.horizon_s, {"horizon_s", "s", Positive(1e6),
                        "safety shield: look-ahead of the predicted collision"});
  v.Field(g.margin_m, {"margin_m", "m", Closed(0, 1e3),
                       "safety shield: clearance wanted beyond the sum of the radii"});
}

template <ConfigOf<ShieldAnnealConfig> S, typename V>
void VisitFields(S& g, V& v) {
  v.Field(g.enabled, Plain("enabled",
                           "training: apply the safety shield to an episode with a probability "
                           "falling linearly from 1 at from_episode to 0 at to_episode"));
  v.Field(g.from_episode, {"from_episode", "episodes", Closed(0, 1e9),
                           "shield anneal: the last episode the shield surely applies to"});
  v.Field(g.to_episode, {"to_episode", "episodes", Closed(1, 1e9),
                         "shield anneal: the first episode it no longer applies to"});
}

inline constexpr EpistemicFallback kEpistemicFallbacks[] = {EpistemicFallback::kOrca,
                                                            EpistemicFallback::kConservative,
                                                            EpistemicFallback::kLookahead};
inline constexpr EnumSpec<EpistemicFallback> kEpistemicFallbackSpec{
    EpistemicFallbackFromName, EpistemicFallbackName, kEpistemicFallbacks};

template <ConfigOf<EpistemicGateConfig> S, typename V>
void VisitFields(S& g, V& v) {
  v.Field(g.enabled, Plain("enabled",
                           "evaluation: hand a robot over to the fallback while zeta of its action "
                           "is above zeta_threshold"));
  v.Field(g.zeta_threshold, {"zeta_threshold", "", Closed(0, 1e6),
                             "epistemic gate: zeta above which the robot hands over (calibrated "
                             "by swarm calibrate-gate)"});
  v.Enum(g.fallback,
         Plain("fallback", "epistemic gate: orca, the shield's most conservative action "
                          "(conservative), or the lookahead planner (lookahead)"),
         kEpistemicFallbackSpec);
}

template <ConfigOf<LearningConfig> S, typename V>
void VisitFields(S& l, V& v) {
  v.Enum(l.mode,
         Plain("mode",
               "sync: new model versions at episode boundaries (reproducible); async: whenever one "
               "is ready"),
         kLearningModeSpec);
  v.Enum(l.sharing,
         Plain("sharing", "one model for every formation robot, or one per robot (paper VII-D)"),
         kModelSharingSpec);
  v.Field(l.observation_bodies, {"observation_bodies", "", Closed(1, 1000),
                                 "other bodies in the observation, nearest first (Fig. 7: all 7)"});
  v.Field(l.sensing_range_m, {"sensing_range_m", "m", Closed(1e-3, 1e6),
                              "distance at which missing bodies are padded"});
  v.Field(l.observation_horizon_s, {"observation_horizon_s", "s", Closed(1e-3, 1e6),
                                    "look-ahead of the closest-approach features"});
  v.Field(l.hidden_sizes, FieldInfo("hidden_sizes", "units", Closed(1, 65536),
                                    "hidden layer widths of the network (paper VII-D: 64)")
                              .NonEmpty());
  v.Field(l.atoms, {"atoms", "", Closed(2, 1001), "C51 atoms (Bellemare et al. 2017: 51)"});
  v.Field(l.v_min, {"v_min", "", Closed(-1e6, 1e6), "smallest C51 atom (return units)"});
  v.Field(l.v_max, {"v_max", "", Closed(-1e6, 1e6), "largest C51 atom (return units), > v_min"});
  v.Field(l.discount, {"discount", "", Closed(0, 1), "gamma of the Bellman targets"});
  v.Field(l.n_step, {"n_step", "steps", Closed(1, 255),
                     "rewards summed per Bellman backup (Rainbow: 3); 1 is one-step Q-learning"});
  v.Field(l.batch_size, {"batch_size", "", Closed(1, 65536), "minibatch size (paper VII-D: 512)"});
  v.Field(l.replay_capacity,
          {"replay_capacity", "transitions", Closed(1, 1e8), "replay ring size per model"});
  v.Field(l.lr_start,
          {"lr_start", "", Closed(1e-12, 1), "initial learning rate (paper VII-D: 1e-3)"});
  v.Field(l.lr_end, {"lr_end", "", Closed(1e-12, 1), "final learning rate (paper VII-D: 1e-5)"});
  v.Field(l.lr_decay_steps,
          {"lr_decay_steps", "train steps", Closed(1, 1e12),
           "geometric decay from lr_start to lr_end over this many optimiser steps"});
  v.Field(l.max_grad_norm, {"max_grad_norm", "", Closed(1e-9, 1e9), "global-norm gradient clip"});
  v.Field(l.prior_lambda,
          {"prior_lambda", "", Closed(1e-9, 1e9), "prior precision of every posterior"});
  v.Field(l.prior_a0, {"prior_a0", "", {1.0, 1e9, true, false}, "inverse-gamma prior shape (> 1)"});
  v.Field(l.prior_b0, {"prior_b0", "", Closed(1e-9, 1e9), "inverse-gamma prior scale"});
  v.Field(l.refit_samples, {"refit_samples", "transitions", Closed(1, 1e8),
                            "most recent transitions every posterior refit uses"});
  v.Field(l.refit_threads, {"refit_threads", "threads", Closed(1, 256),
                            "threads the posterior refit spreads its work over (the result "
                            "does not depend on it)"});
  v.Field(l.learning_starts, {"learning_starts", "transitions", Closed(0, 1e9),
                              "transitions stored before training starts"});
  v.Field(l.train_steps_per_transition, {"train_steps_per_transition", "", Closed(0, 1000),
                                         "optimiser steps per stored transition"});
  v.Field(l.publish_every_episodes, {"publish_every_episodes", "episodes", Closed(1, 1e6),
                                     "sync mode: a new model version after this many episodes"});
  v.Field(
      l.collision_reward,
      {"collision_reward", "", Closed(-1e6, 0),
       "training reward of a collision, in place of Eq. 16's -0.25 (docs/results/formation.md)"});
  v.Field(l.correction_cost,
          {"correction_cost", "per step", Closed(0, 1e6),
           "training cost of a full correction (on-demand avoidance); scales with its size"});
  v.Field(l.formation_cost,
          {"formation_cost", "per m per step", Closed(0, 1e6),
           "training cost of the robot's formation error (mean over its in-neighbours)"});
  v.Field(l.proximity_cost,
          {"proximity_cost", "per step", Closed(0, 1e6),
           "training cost of coming closer than proximity_margin_m to a body, at contact"});
  v.Field(l.proximity_margin_m,
          {"proximity_margin_m", "m", Closed(1e-6, 1e3),
           "clearance below which the proximity cost grows linearly to its full value"});
  v.Struct(l.threat_gate, Plain("threat_gate",
                                "when the learned correction applies (core/formation/threat_gate"
                                ".hpp); off by default"));
  v.Struct(l.safety_shield, Plain("safety_shield",
                                  "which of the model's actions may be taken "
                                  "(core/formation/safety_shield.hpp); off by default"));
  v.Field(l.veto_counterfactuals,
          Plain("veto_counterfactuals",
                "training with the shield: each vetoed action also yields the transition "
                "(observation, vetoed action, collision_reward, terminal)"));
  v.Field(l.veto_counterfactual_within_s,
          {"veto_counterfactual_within_s", "s", Positive(1e6),
           "veto counterfactuals only for vetoed actions whose predicted contact comes within "
           "this time"});
  v.Struct(l.shield_anneal, Plain("shield_anneal",
                                  "training: the safety shield annealed off over the episodes "
                                  "(core/formation/shield_anneal.hpp); off by default"));
  v.Struct(l.epistemic_gate, Plain("epistemic_gate",
                                   "when a frozen policy hands over to a safe controller "
                                   "(robot_agent/learned_policy.hpp); off by default"));
  v.Field(l.ids_lambda, {"ids_lambda", "", Closed(0, 1e6), "IDS confidence width, Eq. 10"});
  v.Field(l.ids_regret_exponent, {"ids_regret_exponent", "", Closed(1e-3, 10),
                                  "IDS: p of the ratio Delta^p / I (Eq. 9-11)"});
  v.Enum(l.ids_scale,
         Plain("ids_scale",
               "IDS epistemic variance: unit = phi' Sigma phi (Eq. 7), noise-scaled = times "
               "b/(a-1) (the bandit's)"),
         kPosteriorScaleSpec);
  v.Field(l.ids_intrinsic_floor, {"ids_intrinsic_floor", "", Closed(1e-9, 1e6),
                                  "floor of the Eq. 12 intrinsic variance (Nikolov et al.: 0.25)"});
  v.Field(l.thompson_resample_interval, {"thompson_resample_interval", "decisions", Closed(0, 1e9),
                                         "BNL-TS weight redraws (0: once per episode)"});
  v.Enum(l.thompson_scale,
         Plain("thompson_scale",
               "BNL-TS draws: unit = w ~ N(mu, Sigma), noise-scaled = also sigma^2 ~ IG(a, b)"),
         kPosteriorScaleSpec);
  v.Field(l.epsilon_start,
          {"epsilon_start", "", Closed(0, 1), "DQN: initial exploration probability"});
  v.Field(l.epsilon_end, {"epsilon_end", "", Closed(0, 1), "DQN: final exploration probability"});
  v.Field(l.epsilon_anneal_transitions, {"epsilon_anneal_transitions", "transitions",
                                         Closed(1, 1e12), "DQN: linear anneal length"});
  v.Field(l.local_posterior_updates,
          Plain("local_posterior_updates",
                "agents absorb their own experience by rank-one updates between versions"));
  v.Field(l.experience_batch, {"experience_batch", "transitions", Closed(1, 100000),
                               "transitions per swarm/experience sample"});
  v.Field(l.checkpoint_every_episodes,
          {"checkpoint_every_episodes", "episodes", Closed(1, 1e9),
           "the learner writes a checkpoint after this many episodes"});
  v.Field(l.sync_timeout_s,
          {"sync_timeout_s", "s", Closed(1e-3, 1e6),
           "sync mode: longest wait for a model version or an episode's experience"});
  v.Field(l.async_publish_every_steps,
          {"async_publish_every_steps", "train steps", Closed(1, 1e9),
           "async mode: a new model version after this many optimiser steps"});
}

}  // namespace swarm::core::config
