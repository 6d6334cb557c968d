#include "robot_agent/experience_outbox.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace swarm::robot_agent {

namespace {

// Moves the first min(limit, from->size()) transitions of *from to the end of *to.
void MoveFront(std::size_t limit, std::vector<core::learning::Transition>* from,
               std::vector<core::learning::Transition>* to) {
  const auto n = static_cast<long>(std::min(limit, from->size()));
  to->insert(to->end(), std::make_move_iterator(from->begin()),
             std::make_move_iterator(from->begin() + n));
  from->erase(from->begin(), from->begin() + n);
}

}  // namespace

ExperienceOutbox::ExperienceOutbox(int robot_id, int batch_size, std::uint32_t source)
    : robot_id_(robot_id), batch_size_(static_cast<std::size_t>(batch_size)), source_(source) {
  if (batch_size < 1) throw std::invalid_argument("ExperienceOutbox: batch_size must be >= 1");
}

void ExperienceOutbox::Emit(bool last, std::uint32_t version) {
  core::formation::ExperienceBatch b;
  b.robot_id = robot_id_;
  b.episode = episode_;
  b.sequence = sequence_++;
  b.source = source_;
  b.last_of_episode = last;
  b.policy_version = version;
  MoveFront(batch_size_, &pending_, &b.transitions);
  MoveFront(batch_size_, &pending_counterfactuals_, &b.counterfactuals);
  ready_.push_back(std::move(b));
}

void ExperienceOutbox::Add(int episode, std::uint32_t version,
                           std::vector<core::learning::Transition> transitions,
                           std::vector<core::learning::Transition> counterfactuals) {
  if (episode != episode_) {
    CloseEpisode(episode_, version);
    episode_ = episode;
    sequence_ = 0;
  }
  for (core::learning::Transition& t : transitions) pending_.push_back(std::move(t));
  for (core::learning::Transition& t : counterfactuals) {
    pending_counterfactuals_.push_back(std::move(t));
  }
  while (pending_.size() >= batch_size_ || pending_counterfactuals_.size() >= batch_size_) {
    Emit(/*last=*/false, version);
  }
}

void ExperienceOutbox::CloseEpisode(int episode, std::uint32_t version) {
  if (episode_ < 0 || episode != episode_) return;
  do {
    Emit(/*last=*/pending_.size() <= batch_size_ && pending_counterfactuals_.size() <= batch_size_,
         version);
  } while (!pending_.empty() || !pending_counterfactuals_.empty());
  episode_ = -1;
}

}  // namespace swarm::robot_agent
