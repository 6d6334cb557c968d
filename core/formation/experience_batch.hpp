#pragma once
/// A batch of one robot's transitions, as agents send them on `swarm/experience` and as the
/// in-process runner hands them over. Batches of one (robot, episode, source) are numbered 0,
/// 1, ...; the last one of an episode says so (it may be empty), which is how the learner knows
/// that a robot's experience of that episode is complete. `source` tells apart the streams of
/// one robot's successive agent processes: a restarted agent numbers its batches from 0 again.
/// `counterfactuals` are one-step terminal transitions of actions the safety shield vetoed
/// (learning.veto_counterfactuals, robot_agent/learned_policy.hpp): never taken, so they are no
/// part of the robot's stream and its n-step windows; the learner stores them as they are.

#include <cstdint>
#include <vector>

#include "core/learning/transition.hpp"

namespace swarm::core::formation {

struct ExperienceBatch {
  int robot_id{0};
  int episode{0};
  int sequence{0};
  std::uint32_t source{0};  ///< 0 for the first agent process, distinct after a restart
  bool last_of_episode{false};
  std::uint32_t policy_version{0};  ///< the model version the transitions were collected with
  std::vector<learning::Transition> transitions;
  std::vector<learning::Transition> counterfactuals;
};

}  // namespace swarm::core::formation
