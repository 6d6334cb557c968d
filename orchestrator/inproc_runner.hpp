#pragma once
/// The in-process transport (`swarm run --transport inproc`): the same World, RobotAgent and
/// Learner logic in one process, lockstep, no DDS. It feeds every agent exactly what a DDS agent
/// receives: world_state(k) and its in-neighbours' agent_state(k) (AgentStateFromSnapshot), and
/// handles the robots in ascending id order, so a DDS run in sync mode reproduces it byte for
/// byte. With a learned policy it follows the sync protocol of learner/learner.hpp: at every
/// episode start each agent installs the model version that episode requires; at every episode
/// end the agents hand their experience to the learner, which trains and publishes.

#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/formation/metrics.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "learner/checkpoint.hpp"
#include "learner/learner.hpp"

namespace swarm::orchestrator {

struct InprocOptions {
  /// trajectories.csv, and decisions.csv for a learned policy (false also skips keeping the rows
  /// in memory)
  bool write_trajectories{true};
  bool write_episodes{true};      ///< episodes.csv
  std::uint64_t run_id{0};
  /// Evaluation of a frozen learned policy: one snapshot per model (as the learner would have
  /// published them). Empty: a learned policy trains with an in-process learner.
  std::vector<core::learning::QPolicySnapshot> frozen_models;
  /// Called after the learner processed each episode (e.g. to write checkpoints).
  std::function<void(const learner::Learner&)> after_episode;
  /// Called once when the episode loop ends, finished or interrupted (should_stop), with the
  /// learner as it stands after the last finished episode (the final checkpoint).
  std::function<void(const learner::Learner&)> at_end;
  /// Called after each episode with its result (progress display).
  std::function<void(const core::formation::EpisodeResult&)> on_episode;
  /// Called with every snapshot the run records (tick 0 of each episode and after every step),
  /// on the tick path: the live view's tap (orchestrator/live_view_feed.hpp). Must be cheap.
  std::function<void(const core::formation::WorldSnapshot&)> on_snapshot;
  /// Polled before every tick; true ends the run at once (SIGINT/SIGTERM). The episode in
  /// progress is dropped: the files hold the finished episodes only.
  std::function<bool()> should_stop;
  /// A resumed run: play episodes first_episode.. and append to the result files; the learner
  /// starts from `resume` (a training checkpoint of this run), and its agents absorb the updates
  /// it holds for them (TrainingCheckpoint::actors) after their first install.
  int first_episode{0};
  bool append{false};
  const learner::TrainingCheckpoint* resume{nullptr};
};

struct InprocResult {
  core::formation::RunMetrics metrics;
  double wall_seconds{0.0};  ///< time spent in the episode loop
  /// The learner's counters, when the run trained.
  std::optional<learner::LearnerStats> learner;
  /// Newest model version when the run ended (0 without learning).
  std::uint32_t final_version{0};
  /// should_stop ended the run before its last episode.
  bool interrupted{false};
};

/// Runs config.run.episodes episodes with config.run.seed and config.run.policy. If out_dir is
/// given it must exist (or be creatable) and receives trajectories.csv, episodes.csv,
/// decisions.csv (learned policies) and logs/episode_times.csv, streamed episode by episode (world_sim/result_files.hpp).
/// Throws std::invalid_argument for an invalid config or frozen models that do not fit,
/// runfiles::WriteError when a result file or (through after_episode) a checkpoint cannot be
/// written: the files then hold the finished episodes in whole rows (world_sim/result_files.hpp).
InprocResult RunInproc(const core::config::RunConfig& config,
                       const std::optional<std::filesystem::path>& out_dir,
                       const InprocOptions& options = {});

}  // namespace swarm::orchestrator
