#pragma once
/// Learner traffic <-> wire (STYLE.md principle 13): model versions on `swarm/policy` and
/// experience batches on `swarm/experience`. Floats and doubles are copied bit for bit, so a model
/// that crosses DDS acts exactly like the learner's own copy (the inproc = DDS test relies on it).

#include <cstdint>
#include <vector>

#include "core/formation/experience_batch.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "idl/run_shape.hpp"
#include "swarm.h"

namespace swarm::wire {

/// A wire Policy whose sequences point into owned buffers (valid while this object lives and is
/// not refilled).
class PolicyMessage {
 public:
  void Fill(const core::learning::QPolicySnapshot& snapshot, std::uint32_t model_id,
            std::uint64_t run_id);
  const swarm_wire_Policy& msg() const { return msg_; }

 private:
  std::vector<std::int32_t> layer_sizes_;
  std::vector<float> weights_;
  std::vector<std::vector<double>> factors_;
  std::vector<std::vector<double>> phi_y_;
  std::vector<swarm_wire_ActionPosterior> posteriors_;
  swarm_wire_Policy msg_{};
};

/// The snapshot carried by a wire Policy, if it fits the run (idl/run_shape.hpp). Refused:
/// - shape: num_actions, atoms or the network's layer sizes differ from the run's, a parameter
///   count that does not match them, a posterior count that is not the run's (num_actions for
///   a Bayesian policy, 0 for DQN), a packed
///   factor that is not d (d + 1) / 2 values or a phi_y that is not d;
/// - range: a model id outside the run's, a negative transition or observation count, a
///   negative y'y, a discount outside [0, 1], v_min >= v_max;
/// - non_finite: any NaN or infinity (weights, factors, phi_y, y'y, support);
/// - not_positive_definite: a factor diagonal entry that is not > 0;
/// - prior: prior lambda, a0 or b0 not > 0.
/// The version is not checked: any number is a valid version; who may publish is provenance's
/// question (only the run's learner, idl/provenance.hpp).
Checked<core::learning::QPolicySnapshot> FromWire(const swarm_wire_Policy& msg,
                                                  const RunShape& shape);

/// A wire Experience with owned buffers, as PolicyMessage.
class ExperienceMessage {
 public:
  void Fill(const core::formation::ExperienceBatch& batch, std::uint64_t run_id);
  const swarm_wire_Experience& msg() const { return msg_; }

 private:
  std::vector<std::vector<float>> obs_;
  std::vector<std::vector<float>> next_obs_;
  std::vector<swarm_wire_Transition> transitions_;
  swarm_wire_Experience msg_{};
};

/// The batch carried by a wire Experience, if it fits the run. Refused:
/// - shape: an observation or next observation that is not observation_size values;
/// - range: a robot id, episode (outside 0..episodes-1) or negative batch index, an action
///   outside 0..num_actions-1;
/// - non_finite: a NaN or infinite observation value or reward.
Checked<core::formation::ExperienceBatch> FromWire(const swarm_wire_Experience& msg,
                                                   const RunShape& shape);

}  // namespace swarm::wire
