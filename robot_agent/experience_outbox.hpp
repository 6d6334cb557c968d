#pragma once
/// An agent's outgoing experience (no DDS): its learned policy's transitions grouped into
/// numbered batches of at most `batch_size` per (robot, episode), the last one of each episode
/// flagged (the learner's completeness signal, core/formation/experience_batch.hpp). Batches
/// wait here until the transport takes them, so a full DDS writer never blocks a tick.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "core/formation/experience_batch.hpp"
#include "core/learning/transition.hpp"

namespace swarm::robot_agent {

class ExperienceOutbox {
 public:
  /// batch_size >= 1 (std::invalid_argument otherwise).
  /// source: ExperienceBatch::source of every batch this outbox makes.
  ExperienceOutbox(int robot_id, int batch_size, std::uint32_t source = 0);

  /// Transitions of `episode` collected with model `version`, and the counterfactuals of its
  /// vetoed actions (core/formation/experience_batch.hpp), which ride in the same batches, at
  /// most batch_size of each kind per batch. A new episode first closes the open one (its last
  /// batch may then be empty: a restarted or stalled agent still completes it). Full batches
  /// become ready at once.
  void Add(int episode, std::uint32_t version, std::vector<core::learning::Transition> transitions,
           std::vector<core::learning::Transition> counterfactuals = {});
  /// Closes `episode` (if open): the rest goes out as its last batch.
  void CloseEpisode(int episode, std::uint32_t version);

  /// Batches ready to send, oldest first.
  bool Empty() const { return ready_.empty(); }
  const core::formation::ExperienceBatch& Front() const { return ready_.front(); }
  void Pop() { ready_.pop_front(); }
  std::size_t Ready() const { return ready_.size(); }

 private:
  void Emit(bool last, std::uint32_t version);

  int robot_id_;
  std::size_t batch_size_;
  std::uint32_t source_;
  int episode_{-1};  ///< open episode, -1 if none
  int sequence_{0};
  std::vector<core::learning::Transition> pending_;
  std::vector<core::learning::Transition> pending_counterfactuals_;
  std::deque<core::formation::ExperienceBatch> ready_;
};

}  // namespace swarm::robot_agent
