#pragma once
/// The declaration of the learner's progress and statistics (core/math/state_fields.hpp says how
/// it is used): what a training checkpoint stores after the models, in this order. Adding a
/// member to LearnerStats or LearnerProgress means declaring it here and bumping
/// kCheckpointFormat (learner/checkpoint.hpp); tests/learner/state_fields_test.cpp fails until
/// the declaration lists every member. The agents' updates since the last publication
/// (ActorUpdates) follow from format 5 on.

#include "core/math/state_fields.hpp"
#include "learner/learner.hpp"

namespace swarm::learner {

template <core::math::StateOf<LearnerStats> S, typename V>
void VisitFields(S& s, V& v) {
  using core::math::StateField;
  v.Field(s.transitions, StateField{"transitions"});
  v.Field(s.train_steps, StateField{"train_steps"});
  v.Field(s.episodes_processed, StateField{"episodes_processed"});
  v.Field(s.incomplete_episodes, StateField{"incomplete_episodes"});
  v.Field(s.late_batches, StateField{"late_batches"});
  v.Field(s.last_loss, StateField{"last_loss"});
}

template <core::math::StateOf<LearnerProgress> S, typename V>
void VisitFields(S& p, V& v) {
  using core::math::StateField;
  v.Field(p.next_episode, StateField{"next_episode"});
  v.Field(p.train_budget, StateField{"train_budget"});
  v.Field(p.train_rng, StateField{"train_rng"});
  v.Field(p.steps_since_publish, StateField{"steps_since_publish"});
  v.Struct(p.stats, StateField{"stats"});
}

template <core::math::StateOf<core::learning::Transition> S, typename V>
void VisitFields(S& t, V& v) {
  using core::math::StateField;
  v.Field(t.obs, StateField{"obs"});
  v.Field(t.action, StateField{"action"});
  v.Field(t.reward, StateField{"reward"});
  v.Field(t.next_obs, StateField{"next_obs"});
  v.Field(t.terminal, StateField{"terminal"});
  v.Field(t.steps, StateField{"steps"});
}

/// Stored from format 5 on, after the progress (learner/checkpoint.hpp).
template <core::math::StateOf<ActorUpdates> S, typename V>
void VisitFields(S& a, V& v) {
  v.StructList(a.transitions, core::math::StateField{"transitions"});
}

}  // namespace swarm::learner
