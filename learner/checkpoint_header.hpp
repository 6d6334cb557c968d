#pragma once
/// The header of a learner checkpoint: what its models were trained for, declared once
/// (VisitFields below, core/math/state_fields.hpp) with, per field, what a run must share with
/// it. The checkpoint writer and reader (learner/checkpoint_codec.hpp) and the compatibility
/// fingerprint (learner/checkpoint_fingerprint.hpp) both walk this one declaration.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config/learning_schema.hpp"
#include "core/config/run_config.hpp"
#include "core/math/state_fields.hpp"

namespace swarm::learner {

/// The learning settings a training run must keep to be continued: the network's shape, the C51
/// support, the targets' discount and n-step length, the posteriors' prior and the replay size
/// (config keys learning.*). Changing any of them mid-run would train on another support or other
/// targets than the models learned, and publish models labelled with the old ones.
struct TrainingSettings {
  std::vector<int> hidden_sizes;
  int atoms{0};
  double v_min{0.0};
  double v_max{0.0};
  double discount{0.0};
  int n_step{0};
  double prior_lambda{0.0};
  double prior_a0{0.0};
  double prior_b0{0.0};
  int replay_capacity{0};
  bool operator==(const TrainingSettings&) const = default;
};

/// What the models were trained for.
struct CheckpointHeader {
  std::string policy;    ///< "bnl-ids" | "bnl-ts" | "dqn"
  std::string sharing;   ///< "shared" | "per_robot"
  int models{1};
  int observation_bodies{7};
  double sensing_range_m{10.0};
  double observation_horizon_s{3.0};
  int obs_dim{0};
  std::vector<double> speed_deltas_mps;
  std::vector<double> heading_deltas_rad;
  std::int64_t episodes{0};  ///< episodes trained when it was written
  std::uint64_t seed{0};     ///< the training run's master seed
  std::string scenario;      ///< the training run's scenario name
  core::config::ThreatGateConfig threat_gate;      ///< the gate it was trained with
  core::config::SafetyShieldConfig safety_shield;  ///< the shield it was trained with
  /// Recorded from format 4 on; nullopt for a checkpoint read from formats 1-3, which did not
  /// record them (such a training checkpoint cannot be resumed: CheckResumable says why).
  std::optional<TrainingSettings> training;
  /// The epistemic gate calibrated for these models (`swarm calibrate-gate`), stored from format
  /// 6 on after the declared fields (VisitHeaderExtensions); nullopt when read from formats 1-5
  /// or never calibrated: the gate stays off.
  std::optional<core::config::EpistemicGateConfig> epistemic_gate;
  bool operator==(const CheckpointHeader&) const = default;
};

/// What a run must share with a checkpoint's field to use it.
enum class Match {
  kRecorded,  ///< nothing: recorded for the record (or adopted: the gate and the shield)
  kModel,     ///< equal to use the models at all (evaluate, serve, resume, average)
  kTraining,  ///< equal to continue training them (resume, average)
};

/// One header field: its key (the config key it comes from, which messages name) and its Match.
struct HeaderField {
  const char* key;
  Match match;
};

template <core::math::StateOf<TrainingSettings> S, typename V>
void VisitFields(S& t, V& v) {
  using core::math::StateField;
  v.Field(t.hidden_sizes, StateField{"hidden_sizes"});
  v.Field(t.atoms, StateField{"atoms"});
  v.Field(t.v_min, StateField{"v_min"});
  v.Field(t.v_max, StateField{"v_max"});
  v.Field(t.discount, StateField{"discount"});
  v.Field(t.n_step, StateField{"n_step"});
  v.Field(t.prior_lambda, StateField{"prior_lambda"});
  v.Field(t.prior_a0, StateField{"prior_a0"});
  v.Field(t.prior_b0, StateField{"prior_b0"});
  v.Field(t.replay_capacity, StateField{"replay_capacity"});
}

/// The header of formats 4 and 5, in this order. The gate and the shield are visited through
/// their config schema (core/config/learning_schema.hpp): their fields are declared once, for
/// YAML and files.
template <core::math::StateOf<CheckpointHeader> S, typename V>
void VisitFields(S& h, V& v) {
  v.Field(h.policy, HeaderField{"run.policy", Match::kModel});
  v.Field(h.sharing, HeaderField{"learning.sharing", Match::kRecorded});
  v.Field(h.models, HeaderField{"models (learning.sharing over the formation robots)",
                                Match::kModel});
  v.Field(h.observation_bodies, HeaderField{"learning.observation_bodies", Match::kModel});
  v.Field(h.sensing_range_m, HeaderField{"learning.sensing_range_m", Match::kModel});
  v.Field(h.observation_horizon_s, HeaderField{"learning.observation_horizon_s", Match::kModel});
  v.Field(h.obs_dim, HeaderField{"observation size", Match::kModel});
  v.Field(h.speed_deltas_mps, HeaderField{"scenario.actions.speed_deltas_mps", Match::kModel});
  v.Field(h.heading_deltas_rad,
          HeaderField{"scenario.actions.heading_deltas_rad", Match::kModel});
  v.Field(h.episodes, HeaderField{"episodes", Match::kRecorded});
  v.Field(h.seed, HeaderField{"run.seed", Match::kRecorded});
  v.Field(h.scenario, HeaderField{"scenario.name", Match::kRecorded});
  v.Struct(h.threat_gate, HeaderField{"learning.threat_gate", Match::kRecorded});
  v.Struct(h.safety_shield, HeaderField{"learning.safety_shield", Match::kRecorded});
  v.Optional(h.training, HeaderField{"learning", Match::kTraining});
}

/// The header fields of format 6 and later, after VisitFields' (one visit per format keeps the
/// older formats readable by the same declaration). Recorded, never matched: the gate belongs to
/// the models it was calibrated for and is adopted by an evaluation (AdoptTrainedFilters).
template <core::math::StateOf<CheckpointHeader> S, typename V>
void VisitHeaderExtensions(S& h, V& v) {
  v.Optional(h.epistemic_gate, HeaderField{"learning.epistemic_gate", Match::kRecorded});
}

/// The header a run of `config` would write after `episodes` episodes.
CheckpointHeader MakeHeader(const core::config::RunConfig& config, std::int64_t episodes);

}  // namespace swarm::learner
