#pragma once
/// The declaration of a QLearner's checkpointed state (core/math/state_fields.hpp says how it is
/// used): the replay buffer and everything QLearner::State exports, in the order a training
/// checkpoint stores them.

#include "core/learning/q_learner.hpp"
#include "core/learning/q_policy_snapshot_fields.hpp"
#include "core/learning/replay_buffer.hpp"
#include "core/math/math_state_fields.hpp"

namespace swarm::core::learning {

template <math::StateOf<ReplayBufferState> S, typename V>
void VisitFields(S& s, V& v) {
  using math::StateField;
  v.Field(s.obs_dim, StateField{"obs_dim"});
  v.Field(s.capacity, StateField{"capacity"});
  v.Field(s.size, StateField{"size"});
  v.Field(s.head, StateField{"head"});
  v.Field(s.total_added, StateField{"total_added"});
  v.Field(s.obs, StateField{"obs"});
  v.Field(s.next_obs, StateField{"next_obs"});
  v.Field(s.actions, StateField{"actions"});
  v.Field(s.rewards, StateField{"rewards"});
  v.Field(s.terminals, StateField{"terminals"});
  v.Field(s.steps, StateField{"steps"});
}

template <math::StateOf<QLearnerState> S, typename V>
void VisitFields(S& s, V& v) {
  using math::StateField;
  v.Struct(s.online, StateField{"online"});
  v.Struct(s.target, StateField{"target"});
  v.Struct(s.adam, StateField{"adam"});
  v.Field(s.train_steps, StateField{"train_steps"});
  v.Struct(s.replay, StateField{"replay"});
  v.Struct(s.latest, StateField{"latest"});
}

}  // namespace swarm::core::learning
