#include "orchestrator/run_job.hpp"

#include <unistd.h>

#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include "idl/files/config_loader.hpp"
#include "orchestrator/host_probe.hpp"
#include "orchestrator/run_folder_lock.hpp"

namespace swarm::orchestrator {

namespace fs = std::filesystem;

namespace {

// What a run writes into its folder (world: the CSV files and logs/world_stats.json; learner:
// checkpoints/ and logs/learner_stats.json; orchestrator: the rest, DDS Security credentials
// included).
constexpr const char* kRunOutputs[] = {"config.yaml",      "metrics.json", "episodes.csv",
                                       "trajectories.csv", "logs",         "plots",
                                       "checkpoints",      "security",
                                       "decisions.csv",    "replay.html",
                                       "exploration.csv",  kExperimentRecordName};

runfiles::ConfigError OutError(const std::string& message) {
  return runfiles::ConfigError("command line", "--out", message);
}

// --out of a fresh run: an existing folder (empty but for a lock file, unless `force`), or a
// path whose nearest existing ancestor is a folder this process may write into.
void CheckOutFolder(const fs::path& out, bool force) {
  std::string quoted = "'";  // appended, not "'" + ...: GCC 12 warns falsely (-Wrestrict)
  quoted += out.string();
  quoted += "'";
  if (fs::exists(out)) {
    if (!fs::is_directory(out)) throw OutError(quoted + " exists and is not a folder");
    if (access(out.c_str(), W_OK | X_OK) != 0) throw OutError("cannot write into " + quoted);
    if (force) return;
    for (const fs::directory_entry& entry : fs::directory_iterator(out)) {
      if (entry.path().filename() == kRunFolderLockName) continue;
      throw OutError(quoted + " is not empty (it holds '" + entry.path().filename().string() +
                     "'); pass --force to overwrite its results, or choose another folder");
    }
    return;
  }
  fs::path ancestor = fs::absolute(out).parent_path();
  while (!fs::exists(ancestor)) ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor)) {
    throw OutError(quoted + " cannot be created: '" + ancestor.string() + "' is not a folder");
  }
  if (access(ancestor.c_str(), W_OK | X_OK) != 0) {
    throw OutError(quoted + " cannot be created: no write permission in '" +
                   ancestor.string() + "'");
  }
}

RunJob Common(const RunOptions& o) {
  RunJob job;
  job.out_dir = o.out_dir;
  job.force = o.force;
  job.transport = o.transport;
  job.progress = o.progress;
  if (o.watch) job.watch_port = o.port;
  return job;
}

RunJob PrepareResume(const RunOptions& o) {
  const fs::path dir = o.resume;
  if (!fs::is_directory(dir)) {
    throw runfiles::ConfigError(dir.string(), "", "--resume needs a run folder");
  }
  RunJob job = Common(o);
  job.out_dir = dir;
  job.config = runfiles::LoadRunConfig(dir / "config.yaml");
  // Without --episodes, the experiment's own length, not the override config.yaml may hold.
  const std::optional<ExperimentRecord> experiment = ReadExperimentRecord(dir);
  RunOptions overrides;
  overrides.config = dir / "config.yaml";
  overrides.episodes = o.episodes;
  if (!o.episodes && experiment) overrides.episodes = experiment->episodes;
  overrides.secure = o.secure;
  overrides.transport = o.transport;
  ApplyOverrides(overrides, &job.config);
  if (!core::config::IsLearned(job.config.run.policy)) {
    throw runfiles::ConfigError((dir / "config.yaml").string(), "run.policy",
                                "--resume continues a learning run; this one runs '" +
                                    std::string(core::config::PolicyKindName(job.config.run.policy)) +
                                    "'");
  }
  const fs::path ckpt = learner::TrainingCheckpointPath(dir);
  job.resume_checkpoint = learner::ReadTrainingCheckpoint(ckpt);
  learner::CheckResumable(job.resume_checkpoint->header, job.config, ckpt);
  job.first_episode = job.resume_checkpoint->progress.next_episode;
  if (job.first_episode >= job.config.run.episodes) {
    throw runfiles::ConfigError(ckpt.string(), "--episodes",
                                "the checkpoint is at episode " +
                                    std::to_string(job.first_episode) + " of " +
                                    std::to_string(job.config.run.episodes) +
                                    "; pass a larger --episodes to train on");
  }
  job.resume = true;
  return job;
}

RunJob PrepareEval(const RunOptions& o) {
  RunJob job = Common(o);
  job.config = runfiles::LoadRunConfig(o.config);
  CheckOutFolder(o.out_dir, o.force);
  // A run folder stands for the policy checkpoint it holds.
  const fs::path checkpoint = fs::is_directory(o.checkpoint)
                                  ? learner::PolicyCheckpointPath(o.checkpoint)
                                  : fs::path(o.checkpoint);
  const learner::PolicyCheckpoint ckpt = learner::ReadPolicyCheckpoint(checkpoint);
  RunOptions overrides = o;
  overrides.policy = ckpt.header.policy;
  if (!o.seed) {
    const std::uint64_t config_seed = job.config.run.seed;
    overrides.seed = UnseenEvaluationSeed(config_seed, ckpt.header.seed);
    const std::string trained = "the checkpoint was trained with seed " +
                                std::to_string(ckpt.header.seed) + "; --seed N chooses another)";
    job.notes.push_back(
        "seed " + std::to_string(*overrides.seed) +
        (*overrides.seed == config_seed
             ? " (the config's run.seed; " + trained
             : " (not the config's run.seed " + std::to_string(config_seed) + ": " + trained));
  }
  ApplyOverrides(overrides, &job.config);
  learner::AdoptEvalCheckpoint(ckpt, checkpoint, &job.config);
  if (o.no_shield) job.config.learning.safety_shield.enabled = false;
  if (!ckpt.header.epistemic_gate && !job.config.learning.epistemic_gate.enabled) {
    std::cerr << "swarm eval: " << checkpoint.string()
              << " has no calibrated epistemic gate (written before format 6, or never "
                 "calibrated): evaluating without it (swarm calibrate-gate adds one)\n";
  }
  if (o.no_gate) job.config.learning.epistemic_gate.enabled = false;
  job.eval = true;
  job.checkpoint_file = fs::absolute(checkpoint);
  job.frozen_models = ckpt.models;
  return job;
}

// DDS Security protects DDS traffic; an in-process run has none, and would silently not be what
// the config asked for.
RunJob RefuseInprocSecurity(RunJob job) {
  if (job.transport == Transport::kInproc && job.config.security.enabled) {
    throw runfiles::ConfigError("command line", "--transport",
                                "security.enabled (--secure) needs --transport dds");
  }
  return job;
}

RunJob PrepareRun(const RunOptions& o) {
  RunJob job = Common(o);
  job.config = runfiles::LoadRunConfig(o.config);
  const int own_episodes = job.config.run.episodes;
  ApplyOverrides(o, &job.config);
  if (core::config::IsLearned(job.config.run.policy)) {
    job.experiment = ExperimentRecord{o.config.string(), own_episodes};
  }
  CheckOutFolder(o.out_dir, o.force);
  return job;
}

// A run on several hosts: every host answers through its launcher and has its address, before
// anything is created or started.
RunJob ProbeEveryHost(RunJob job, const fs::path& config_file) {
  if (job.transport == Transport::kDds && core::config::IsMultiHost(job.config.hosts)) {
    ProbeHosts(job.config.hosts, config_file.string());
  }
  return job;
}

}  // namespace

RunJob PrepareJob(const CliCommand& command) {
  const RunOptions& o = command.options;
  const fs::path config_file = o.resume.empty() ? o.config : fs::path(o.resume) / "config.yaml";
  if (command.verb == CliCommand::Verb::kEval) {
    return ProbeEveryHost(RefuseInprocSecurity(PrepareEval(o)), config_file);
  }
  if (!o.resume.empty()) {
    return ProbeEveryHost(RefuseInprocSecurity(PrepareResume(o)), config_file);
  }
  return ProbeEveryHost(RefuseInprocSecurity(PrepareRun(o)), config_file);
}

std::uint64_t UnseenEvaluationSeed(std::uint64_t config_seed, std::uint64_t training_seed) {
  if (config_seed != training_seed) return config_seed;
  return training_seed == std::numeric_limits<std::uint64_t>::max() ? training_seed - 1
                                                                     : training_seed + 1;
}

const fs::path& TargetFolder(const RunOptions& options) {
  return options.resume.empty() ? options.out_dir : options.resume;
}

void RemoveRunOutputs(const fs::path& run_dir) {
  for (const char* name : kRunOutputs) fs::remove_all(run_dir / name);
}


}  // namespace swarm::orchestrator
