#pragma once
/// What a `swarm run` / `swarm eval` command line asks for, resolved and checked before anything
/// is created or started (bad input: exit 2 with one line naming the file and the problem).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "learner/checkpoint.hpp"
#include "orchestrator/cli.hpp"

namespace swarm::orchestrator {

struct RunJob {
  core::config::RunConfig config;
  std::filesystem::path out_dir;
  /// --force: out_dir may hold an earlier run, whose results are removed before this one writes.
  bool force{false};
  Transport transport{Transport::kDds};
  std::string progress{"auto"};
  /// --watch: the live view's port on 127.0.0.1 (orchestrator/live_view.hpp; 0: a free one).
  std::optional<int> watch_port;
  /// First episode played: 0, or where a resumed run's checkpoint left off.
  int first_episode{0};
  /// A resumed run: results go after the episodes already on disk, the learner starts from the
  /// run's training checkpoint (held here for the in-process transport).
  bool resume{false};
  std::optional<learner::TrainingCheckpoint> resume_checkpoint;
  /// Evaluation: the frozen models and the file they came from (the DDS learner serves it).
  bool eval{false};
  std::filesystem::path checkpoint_file;
  std::vector<core::learning::QPolicySnapshot> frozen_models;
};

/// Resolves the command. run: loads CONFIG and applies the overrides. run --resume: loads
/// RUN_DIR/config.yaml (overrides: --episodes, --transport, --progress) and the training
/// checkpoint; there must be episodes left to play. eval: loads CONFIG and the checkpoint, takes
/// the policy kind from the checkpoint, and checks that it fits the scenario. run and eval check
/// --out: a folder, or a path that can be created as one, holding nothing but a lock file unless
/// --force. Creates nothing. Throws runfiles::ConfigError or learner::CheckpointError.
RunJob PrepareJob(const CliCommand& command);

/// The folder a command writes into: --resume RUN_DIR, else --out DIR.
const std::filesystem::path& TargetFolder(const RunOptions& options);

/// Before a --force run writes: removes from `run_dir` what a run writes there (config.yaml,
/// metrics.json, episodes.csv, trajectories.csv, logs/, plots/, checkpoints/, security/); other
/// files and the lock file stay. Throws std::filesystem::filesystem_error on I/O failure.
void RemoveRunOutputs(const std::filesystem::path& run_dir);

}  // namespace swarm::orchestrator
