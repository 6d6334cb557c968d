#pragma once
/// What a `swarm run` / `swarm eval` command line asks for, resolved and checked before anything
/// is created or started (bad input: exit 2 with one line naming the file and the problem).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "learner/checkpoint.hpp"
#include "orchestrator/cli.hpp"
#include "orchestrator/experiment_record.hpp"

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
  /// A fresh learning run: the config file and its own run.episodes, for experiment.json
  /// (orchestrator/experiment_record.hpp); nullopt for eval, resume and fixed policies.
  std::optional<ExperimentRecord> experiment;
  /// What the command chose that the user did not say, one line each, printed before it runs
  /// (eval without --seed: the seed and why).
  std::vector<std::string> notes;
};

/// The master seed of an evaluation without --seed: the config's run.seed, unless the
/// checkpoint's models were trained with that master seed (every episode's scenario and noise
/// derive from it, core/math/rng.hpp, so the evaluation would replay training's episodes); then
/// the next seed up (down from 2^64 - 1). A checkpoint records one training seed
/// (learner/checkpoint_header.hpp: a resumed run keeps its seed, `swarm average` averages one
/// run's checkpoints).
std::uint64_t UnseenEvaluationSeed(std::uint64_t config_seed, std::uint64_t training_seed);

/// Resolves the command. run: loads CONFIG and applies the overrides. run --resume: loads
/// RUN_DIR/config.yaml (overrides: --episodes, --transport, --progress) and the training
/// checkpoint; without --episodes it plays to experiment.json's episodes (the experiment's own
/// count; config.yaml's for folders without it); there must be episodes left to play. eval:
/// loads CONFIG and the checkpoint, takes the policy kind from the checkpoint, checks that it
/// fits the scenario, and without --seed takes UnseenEvaluationSeed (a note says which). run and eval check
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
