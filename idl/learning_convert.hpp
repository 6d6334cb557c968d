#pragma once
/// Learner traffic <-> wire (STYLE.md principle 13): model versions on `swarm/policy` (driven by
/// the QPolicySnapshot declaration, idl/policy_wire_codec.hpp) and experience batches on
/// `swarm/experience`. Floats and doubles are copied bit for bit, so a model that crosses DDS
/// acts exactly like the learner's own copy (the inproc = DDS test relies on it).

#include <cstdint>
#include <vector>

#include "core/formation/experience_batch.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "idl/policy_wire_codec.hpp"
#include "idl/run_shape.hpp"
#include "swarm.h"

namespace swarm::wire {

/// A wire Policy filled from a snapshot by the declaration (idl/policy_wire_codec.hpp); its
/// sequences point into this object (valid while it lives and is not refilled).
class PolicyMessage {
 public:
  void Fill(const core::learning::QPolicySnapshot& snapshot, std::uint32_t model_id,
            std::uint64_t run_id);
  const swarm_wire_Policy& msg() const { return msg_; }

 private:
  core::learning::QPolicySnapshot snapshot_;
  PolicyWireBuffers buffers_;
  swarm_wire_Policy msg_{};
};

/// The snapshot carried by a wire Policy, if it fits the run (idl/run_shape.hpp). Each declared
/// field is read from its member (idl/policy_wire_fields.hpp) and checked; refused:
/// - shape: num_actions, atoms or the network's layer sizes differ from the run's, a parameter
///   count that does not match them, a posterior count that is not the run's (num_actions for
///   a Bayesian policy, 0 for DQN), a packed factor that is not d (d + 1) / 2 values or a phi_y
///   that is not d;
/// - range: a model id outside the run's, and the declared ranges: a negative transition or
///   observation count, a negative y'y, a discount outside [0, 1]; then v_min >= v_max;
/// - non_finite: any NaN or infinity (weights, factors, phi_y, y'y, support, discount);
/// - not_positive_definite: a factor diagonal entry that is not > 0;
/// - prior: prior lambda, a0 or b0 not finite and > 0.
/// The value checks are the declaration's (core/math/math_state_fields.hpp), the checkpoint
/// reader's too. The version is not checked: any number is a valid version; who may publish is
/// provenance's question (only the run's learner, idl/provenance.hpp).
Checked<core::learning::QPolicySnapshot> FromWire(const swarm_wire_Policy& msg,
                                                  const RunShape& shape);

/// A wire Experience with owned buffers, as PolicyMessage.
class ExperienceMessage {
 public:
  void Fill(const core::formation::ExperienceBatch& batch, std::uint64_t run_id);
  const swarm_wire_Experience& msg() const { return msg_; }

 private:
  // The buffers one wire sequence of transitions points into.
  struct TransitionBuffers {
    std::vector<std::vector<float>> obs;
    std::vector<std::vector<float>> next_obs;
    std::vector<swarm_wire_Transition> transitions;
    dds_sequence_swarm_wire_Transition Fill(const std::vector<core::learning::Transition>& from);
  };
  TransitionBuffers transitions_;
  TransitionBuffers counterfactuals_;
  swarm_wire_Experience msg_{};
};

/// The batch carried by a wire Experience, if it fits the run. Refused:
/// - shape: an observation or next observation that is not observation_size values;
/// - range: a robot id, episode (outside 0..episodes-1) or negative batch index, an action
///   outside 0..num_actions-1;
/// - non_finite: a NaN or infinite observation value or reward.
/// The same for its counterfactuals.
Checked<core::formation::ExperienceBatch> FromWire(const swarm_wire_Experience& msg,
                                                   const RunShape& shape);

}  // namespace swarm::wire
