#include "learner/learner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/formation/action_set.hpp"
#include "core/formation/learning_setup.hpp"
#include "core/formation/observation.hpp"
#include "core/math/rng.hpp"

namespace swarm::learner {

namespace cf = core::formation;
namespace learning = core::learning;

namespace {

const core::config::RunConfig& Checked(const core::config::RunConfig& c) {
  if (!core::config::IsLearned(c.run.policy)) {
    throw std::invalid_argument("Learner: policy '" +
                                std::string(core::config::PolicyKindName(c.run.policy)) +
                                "' does not learn");
  }
  return c;
}

std::string RngText(const core::math::Rng& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}

// Whether one source's batches of an episode are all there: sequences 0..L, L the last one.
bool StreamComplete(const std::map<int, cf::ExperienceBatch>& batches) {
  if (batches.empty() || !batches.rbegin()->second.last_of_episode) return false;
  return batches.rbegin()->first + 1 == static_cast<int>(batches.size());
}

// A robot's experience of an episode is complete when one of its agent processes sent all of
// it (after a restart the old process's stream stays incomplete, the new one completes). In an
// episode a learner joined in progress (JoinAt), the stream's last batch is enough.
template <typename Sources>
bool RobotComplete(const Sources& sources, bool joined = false) {
  for (const auto& [source, stream] : sources) {
    if (StreamComplete(stream)) return true;
    if (joined && !stream.empty() && stream.rbegin()->second.last_of_episode) return true;
  }
  return false;
}

}  // namespace

Learner::Learner(const core::config::RunConfig& config)
    : config_(Checked(config)),
      robots_(core::config::RobotCount(config.scenario)),
      obs_dim_(cf::ObservationSize(cf::MakeObservationConfig(config.learning))),
      actions_(cf::ActionSet(config.scenario.actions).Size()) {
  const learning::QLearnerConfig lc = cf::MakeQLearnerConfig(config.run.policy, config.learning);
  const int n = cf::NumModels(config.learning, config.scenario);
  for (int m = 0; m < n; ++m) {
    const auto mu = static_cast<std::uint64_t>(m);
    core::math::Rng init = core::math::MakeRng(config.run.seed, {kLearnerInitStream, mu});
    models_.emplace_back(obs_dim_, actions_, lc, init);
    train_rngs_.push_back(core::math::MakeRng(config.run.seed, {kLearnerTrainStream, mu}));
  }
  progress_.train_budget.assign(static_cast<std::size_t>(n), 0.0);
  n_step_.assign(static_cast<std::size_t>(robots_),
                 learning::NStepAccumulator(config.learning.n_step, config.learning.discount));
  actors_.resize(static_cast<std::size_t>(robots_));
  counterfactuals_.resize(static_cast<std::size_t>(robots_));
}

int Learner::ModelOf(int robot_id) const { return cf::ModelOf(config_.learning, robot_id); }

void Learner::Receive(cf::ExperienceBatch batch) {
  if (batch.robot_id < 0 || batch.robot_id >= robots_) {
    throw std::invalid_argument("Learner: experience from unknown robot " +
                                std::to_string(batch.robot_id));
  }
  if (batch.episode < 0 || batch.sequence < 0) {
    throw std::invalid_argument("Learner: negative episode or sequence in an experience batch");
  }
  // Checked here, before the batch is queued: a sync batch is ingested only when its episode is
  // processed, far from this call, where a bad transition could not be refused any more.
  const auto check = [&](const learning::Transition& t, const char* kind) {
    if (t.obs.size() != obs_dim_ || t.next_obs.size() != obs_dim_ || t.action < 0 ||
        t.action >= actions_) {
      throw std::invalid_argument("Learner: a " + std::string(kind) + " of robot " +
                                  std::to_string(batch.robot_id) + " has observations of " +
                                  std::to_string(t.obs.size()) + "/" +
                                  std::to_string(t.next_obs.size()) + " values (expected " +
                                  std::to_string(obs_dim_) + ") or action " +
                                  std::to_string(t.action) + " (expected < " +
                                  std::to_string(actions_) + ")");
    }
  };
  for (const learning::Transition& t : batch.transitions) check(t, "transition");
  for (const learning::Transition& t : batch.counterfactuals) check(t, "counterfactual");
  if (config_.learning.mode == core::config::LearningMode::kAsync) {
    Ingest(batch);
    // Episodes are counted by robot 0's ends: there is no episode assembly in async mode.
    if (batch.last_of_episode && batch.robot_id == 0) {
      ++progress_.stats.episodes_processed;
      progress_.next_episode = std::max(progress_.next_episode, batch.episode + 1);
    }
    return;
  }
  if (batch.episode < progress_.next_episode) {
    ++progress_.stats.late_batches;
    return;
  }
  const int sequence = batch.sequence;
  queue_[batch.episode][batch.robot_id][batch.source].try_emplace(sequence, std::move(batch));
}

void Learner::Ingest(const cf::ExperienceBatch& batch) {
  const int m = ModelOf(batch.robot_id);
  learning::QLearner& model = models_[static_cast<std::size_t>(m)];
  learning::NStepAccumulator& n_step = n_step_[static_cast<std::size_t>(batch.robot_id)];
  std::vector<learning::Transition> ready;
  for (const learning::Transition& t : batch.transitions) n_step.Push(t, &ready);
  if (batch.last_of_episode) n_step.Flush(&ready);
  for (const learning::Transition& t : ready) model.Add(t);
  // Counterfactuals of vetoed actions: one-step and terminal already, outside the stream; they
  // wait for the robot's episode to end, so the replay's order does not depend on how the agent
  // grouped them into batches, and add no train budget (the robot took no step for them).
  std::vector<learning::Transition>& waiting =
      counterfactuals_[static_cast<std::size_t>(batch.robot_id)];
  waiting.insert(waiting.end(), batch.counterfactuals.begin(), batch.counterfactuals.end());
  if (batch.last_of_episode) {
    for (const learning::Transition& t : waiting) model.Add(t);
    waiting.clear();
  }
  if (config_.learning.local_posterior_updates) {
    std::vector<learning::Transition>& actor =
        actors_[static_cast<std::size_t>(batch.robot_id)].transitions;
    actor.insert(actor.end(), ready.begin(), ready.end());
  }
  const auto n = static_cast<std::int64_t>(ready.size());
  progress_.stats.transitions += n;
  // The budget grows only once the model may train, so warm-up data does not cause a burst.
  if (model.Replay().TotalAdded() >= config_.learning.learning_starts) {
    progress_.train_budget[static_cast<std::size_t>(m)] +=
        static_cast<double>(n) * config_.learning.train_steps_per_transition;
  }
}

void Learner::Train(int m, int max_steps) {
  double& budget = progress_.train_budget[static_cast<std::size_t>(m)];
  const int steps = std::min(max_steps, static_cast<int>(std::floor(budget)));
  if (steps <= 0) return;
  budget -= steps;
  const learning::QTrainStats s =
      models_[static_cast<std::size_t>(m)].Train(steps, train_rngs_[static_cast<std::size_t>(m)]);
  progress_.stats.train_steps += s.steps;
  if (m == 0) progress_.stats.last_loss = s.mean_loss;
}

void Learner::PublishAll() {
  for (learning::QLearner& model : models_) model.Publish();
  for (ActorUpdates& a : actors_) a.transitions.clear();  // the agents install the new models
}

void Learner::ProcessEpisode(bool* published) {
  const int e = progress_.next_episode;
  const auto it = queue_.find(e);
  bool complete = true;
  if (it != queue_.end()) {
    for (int r = 0; r < robots_; ++r) {
      const auto robot = it->second.find(r);
      if (robot == it->second.end() || !RobotComplete(robot->second)) complete = false;
      if (robot == it->second.end()) continue;
      for (const auto& [source, stream] : robot->second) {
        for (const auto& [sequence, batch] : stream) Ingest(batch);
        // A stream whose last batch never came (a crashed agent) still ends with the episode.
        if (!StreamComplete(stream)) {
          cf::ExperienceBatch end;
          end.robot_id = r;
          end.last_of_episode = true;
          Ingest(end);
        }
      }
    }
    queue_.erase(it);
  } else {
    complete = false;
  }
  if (!complete) ++progress_.stats.incomplete_episodes;
  for (int m = 0; m < NumModels(); ++m) Train(m, std::numeric_limits<int>::max());
  ++progress_.next_episode;
  ++progress_.stats.episodes_processed;
  if (progress_.next_episode % config_.learning.publish_every_episodes == 0) {
    PublishAll();
    *published = true;
  }
}

int Learner::ProcessCompleteEpisodes(bool* published) {
  int processed = 0;
  for (;;) {
    const auto it = queue_.find(progress_.next_episode);
    if (it == queue_.end()) return processed;
    const bool joined = progress_.next_episode == joined_episode_;
    for (int r = 0; r < robots_; ++r) {
      const auto robot = it->second.find(r);
      if (robot == it->second.end() || !RobotComplete(robot->second, joined)) return processed;
    }
    ProcessEpisode(published);
    ++processed;
  }
}

bool Learner::ForceOldestEpisode(bool* published) {
  if (queue_.empty()) return false;
  // Episodes with no experience at all before the oldest queued one are skipped too.
  while (progress_.next_episode < queue_.begin()->first) ProcessEpisode(published);
  ProcessEpisode(published);
  return true;
}

bool Learner::Stalled() const {
  return !queue_.empty() && queue_.rbegin()->first > progress_.next_episode;
}

bool Learner::TrainAsync(int max_steps) {
  bool published = false;
  for (int m = 0; m < NumModels(); ++m) {
    const std::int64_t before = progress_.stats.train_steps;
    Train(m, max_steps);
    if (m == 0) progress_.steps_since_publish += progress_.stats.train_steps - before;
  }
  if (progress_.steps_since_publish >= config_.learning.async_publish_every_steps) {
    PublishAll();
    progress_.steps_since_publish = 0;
    published = true;
  }
  return published;
}

std::uint32_t Learner::RequiredVersion(int episode) const {
  return cf::RequiredVersion(config_.learning, episode);
}

void Learner::SkipTo(int episode, bool* published) {
  while (progress_.next_episode < episode) ProcessEpisode(published);
}

void Learner::JoinAt(int episode, bool in_progress, bool* published) {
  SkipTo(episode, published);
  joined_episode_ = in_progress ? episode : -1;
}

std::vector<learning::QLearnerState> Learner::ModelStates() const {
  std::vector<learning::QLearnerState> out;
  for (const learning::QLearner& m : models_) out.push_back(m.State());
  return out;
}

LearnerProgress Learner::Progress() const {
  LearnerProgress p = progress_;
  p.train_rng.clear();
  for (const core::math::Rng& rng : train_rngs_) p.train_rng.push_back(RngText(rng));
  return p;
}

void Learner::Restore(const std::vector<learning::QLearnerState>& models,
                      const LearnerProgress& progress, const std::vector<ActorUpdates>& actors) {
  const auto n = static_cast<std::size_t>(NumModels());
  if (models.size() != n || progress.train_budget.size() != n || progress.train_rng.size() != n ||
      progress.next_episode < 0) {
    throw std::invalid_argument("Learner::Restore: the checkpoint holds " +
                                std::to_string(models.size()) + " models, this run has " +
                                std::to_string(n));
  }
  if (!actors.empty() && actors.size() != static_cast<std::size_t>(robots_)) {
    throw std::invalid_argument("Learner::Restore: the checkpoint holds the updates of " +
                                std::to_string(actors.size()) + " robots, this run has " +
                                std::to_string(robots_));
  }
  std::vector<core::math::Rng> rngs(n);
  for (std::size_t m = 0; m < n; ++m) {
    std::istringstream in(progress.train_rng[m]);
    in >> rngs[m];
    if (!in) throw std::invalid_argument("Learner::Restore: unreadable random engine state");
  }
  // Each QLearner::Restore leaves its model unchanged on failure; restore on copies first so a
  // bad model further down leaves the learner as it was.
  std::vector<learning::QLearner> restored = models_;
  for (std::size_t m = 0; m < n; ++m) restored[m].Restore(models[m]);
  models_ = std::move(restored);
  train_rngs_ = std::move(rngs);
  progress_ = progress;
  progress_.train_rng.clear();
  queue_.clear();
  for (std::vector<learning::Transition>& waiting : counterfactuals_) waiting.clear();
  actors_ = actors.empty() ? std::vector<ActorUpdates>(static_cast<std::size_t>(robots_)) : actors;
}

}  // namespace swarm::learner
