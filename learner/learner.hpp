#pragma once
/// The central learner's logic (paper §VI-D; no DDS, no files): it aggregates the robots'
/// experience, trains one shared model or one model per formation robot (QLearner, the same
/// code as `bnl-bench mdp`) and publishes numbered model versions.
///
/// Each robot's one-step transitions become n-step ones (learning.n_step) within an episode
/// before they reach the replay buffer (core/learning/n_step.hpp). The counterfactuals of vetoed
/// actions (core/formation/experience_batch.hpp) go to the replay buffer as they are, after the
/// robot's n-step transitions of the episode (whatever the batches' grouping, so a DDS run and
/// its in-process twin store the same replay), and add nothing to the train budget.
///
/// Sync mode (reproducible): batches may arrive in any order; episode e is processed only when
/// every robot's experience of e is complete (one of its sources sent batches 0..L, the last
/// flagged), episodes strictly in order, robots in id order, then sources, then sequence order. After each processed episode every model trains
/// floor(budget) minibatch steps, where the budget grows by train_steps_per_transition per new
/// transition (once a model holds learning_starts transitions); every publish_every_episodes
/// episodes every model publishes, so episode e is played with version RequiredVersion(e).
///
/// Async mode: batches are ingested as they arrive and TrainAsync spends the same budget as
/// soon as it exists, publishing every async_publish_every_steps optimiser steps.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/learning/n_step.hpp"
#include "core/learning/q_learner.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "core/learning/transition.hpp"
#include "core/math/rng.hpp"
#include "core/formation/experience_batch.hpp"

namespace swarm::learner {

/// Stream ids of the learner's randomness: DeriveSeed(seed, {stream, model}).
inline constexpr std::uint64_t kLearnerInitStream = 0x1EA7;
inline constexpr std::uint64_t kLearnerTrainStream = 0x1EA8;

struct LearnerStats {
  std::int64_t transitions{0};        ///< ingested, all models
  std::int64_t train_steps{0};        ///< optimiser steps, all models
  std::int64_t episodes_processed{0};
  std::int64_t incomplete_episodes{0};  ///< processed with some robot's experience missing
  std::int64_t late_batches{0};       ///< arrived after their episode was processed
  double last_loss{0.0};              ///< mean C51 loss of the last train call (model 0)
};

/// What a learner checkpoint holds besides the models.
struct LearnerProgress {
  int next_episode{0};                 ///< first episode not processed yet (sync)
  std::vector<double> train_budget;    ///< per model
  std::vector<std::string> train_rng;  ///< per model, the engine state as text
  std::int64_t steps_since_publish{0};  ///< async
  LearnerStats stats;
};

/// One robot's n-step transitions since the last publication, in order: exactly what its actor
/// absorbed by rank-one updates into the model it holds (learning.local_posterior_updates,
/// robot_agent/learned_policy.hpp: the same n-step windows of the same stream). A resumed agent
/// absorbs them again, so it continues with the posterior it had.
struct ActorUpdates {
  std::vector<core::learning::Transition> transitions;
};

class Learner {
 public:
  /// config.run.policy must be a learned policy (std::invalid_argument otherwise). Models are
  /// initialised from config.run.seed; every model starts at version 0.
  explicit Learner(const core::config::RunConfig& config);

  int NumModels() const { return static_cast<int>(models_.size()); }
  /// The latest snapshot of model m.
  const core::learning::QPolicySnapshot& Model(int m) const { return models_.at(m).Latest(); }
  const core::learning::QLearner& Learning(int m) const { return models_.at(m); }
  /// The model robot `robot_id` acts with.
  int ModelOf(int robot_id) const;

  /// Queues (sync) or ingests (async) a batch. Throws std::invalid_argument, before anything is
  /// queued or changed, for an unknown robot, a negative episode/sequence, or a transition whose
  /// observations are not the observation size or whose action is not one of the run's (the
  /// node refuses such samples at the edge first: learner_node.cpp). Repeats of a batch already
  /// held are ignored.
  void Receive(core::formation::ExperienceBatch batch);

  /// Sync: processes every episode that is complete, in order (file comment). Returns how many
  /// were processed; *published is set if any of them ended with a publication.
  int ProcessCompleteEpisodes(bool* published);
  /// Sync: processes the oldest waiting episode with what has arrived (a robot that never
  /// completes it: crashed or restarted agent). Returns false if nothing is waiting.
  bool ForceOldestEpisode(bool* published);
  /// Sync: whether batches of an episode after NextEpisode() are waiting while NextEpisode()
  /// itself is incomplete (the signal that some robot's experience may never complete).
  bool Stalled() const;

  /// Sync: treats every episode before `episode` as lost (processes them with what has
  /// arrived, publishing on the way so versions keep their episode numbering). A restarted
  /// learner calls it with the first episode it hears of: what was sent to its predecessor
  /// after the last checkpoint is gone.
  void SkipTo(int episode, bool* published);
  /// Sync: a learner started in a running run (a restart) joins it at the world's `episode`:
  /// SkipTo(episode), and if the world is already inside it (`in_progress`) its first batches
  /// went to the predecessor, so each robot's experience of it counts as complete once its last
  /// batch has arrived, whatever came before (processed as incomplete).
  void JoinAt(int episode, bool in_progress, bool* published);

  /// Async: trains up to max_steps steps from the budget; publishes every
  /// async_publish_every_steps. Returns true if it published.
  bool TrainAsync(int max_steps);

  /// The version every robot must hold to play `episode` in sync mode.
  std::uint32_t RequiredVersion(int episode) const;
  /// First episode not processed yet (sync).
  int NextEpisode() const { return progress_.next_episode; }
  const LearnerStats& Stats() const { return progress_.stats; }

  /// Checkpoint export/import: the models' full state and the progress. Restore throws
  /// std::invalid_argument when the state does not fit (model count or sizes).
  std::vector<core::learning::QLearnerState> ModelStates() const;
  LearnerProgress Progress() const;
  /// Per robot (empty lists without local posterior updates).
  const std::vector<ActorUpdates>& ActorUpdatesSincePublication() const { return actors_; }
  /// `actors`: one entry per robot, or none (a checkpoint of format 4 and older did not hold
  /// them; the agents then start from the published model).
  void Restore(const std::vector<core::learning::QLearnerState>& models,
               const LearnerProgress& progress, const std::vector<ActorUpdates>& actors = {});

 private:
  void Ingest(const core::formation::ExperienceBatch& batch);
  // Processes episode next_episode with whatever is queued for it.
  void ProcessEpisode(bool* published);
  void Train(int m, int max_steps);
  void PublishAll();

  core::config::RunConfig config_;
  int robots_;
  int obs_dim_;  ///< values per observation
  int actions_;  ///< discrete actions
  std::vector<core::learning::QLearner> models_;
  std::vector<core::math::Rng> train_rngs_;
  std::vector<core::learning::NStepAccumulator> n_step_;  ///< per robot
  std::vector<ActorUpdates> actors_;                      ///< per robot
  /// Per robot: counterfactuals of its open episode, stored when its stream ends.
  std::vector<std::vector<core::learning::Transition>> counterfactuals_;
  LearnerProgress progress_;
  // Sync queue: episode -> robot -> source -> sequence -> batch.
  using Stream = std::map<int, core::formation::ExperienceBatch>;
  std::map<int, std::map<int, std::map<std::uint32_t, Stream>>> queue_;
  int joined_episode_{-1};  ///< JoinAt's episode in progress (-1: none)
};

}  // namespace swarm::learner
