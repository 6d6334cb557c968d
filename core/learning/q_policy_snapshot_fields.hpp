#pragma once
/// The declaration of QPolicySnapshot's fields (core/math/state_fields.hpp says how it is used):
/// what a policy checkpoint stores per model, in this order, and what the `swarm/policy` wire
/// message carries: idl/policy_wire_fields.hpp names the wire member of each declared field, and
/// a declared field without one fails tests/idl/policy_wire_fields_test.cpp.

#include "core/learning/q_policy_snapshot.hpp"
#include "core/math/math_state_fields.hpp"

namespace swarm::core::learning {

template <math::StateOf<QPolicySnapshot> S, typename V>
void VisitFields(S& s, V& v) {
  using math::StateField;
  v.Field(s.version, StateField{"version"});
  v.Field(s.transitions, StateField{"transitions", math::ValueCheck::kNonNegative});
  v.Field(s.num_actions, StateField{"num_actions"});
  v.Struct(s.support, StateField{"support"});
  v.Struct(s.network, StateField{"network"});
  v.Field(s.discount, StateField{"discount", math::ValueCheck::kUnitInterval});
  v.Struct(s.prior, StateField{"prior"});
  v.StructList(s.posteriors, StateField{"posteriors"});
}

}  // namespace swarm::core::learning
