#pragma once
/// RUN_DIR/experiment.json of a learning run: the config file it was started from and that
/// file's own run.episodes, before any --episodes. config.yaml holds the episodes the run was
/// asked for (the override included, since every process of the run plays them), so this is
/// where `swarm run --resume RUN_DIR` without --episodes finds the experiment's own length:
/// a resume continues to it, not to the last override.
///
///   {"config": "configs/experiments/formation_learn.yaml", "episodes": 3000}

#include <filesystem>
#include <optional>
#include <string>

namespace swarm::orchestrator {

inline constexpr const char* kExperimentRecordName = "experiment.json";

struct ExperimentRecord {
  std::string config;  ///< the config file as named on the command line
  int episodes{0};     ///< its run.episodes (> 0)
};

/// Writes RUN_DIR/experiment.json atomically (runfiles::WriteError naming the file on failure).
void WriteExperimentRecord(const std::filesystem::path& run_dir, const ExperimentRecord& record);

/// RUN_DIR/experiment.json; nullopt when the folder has none (run folders from before it).
/// Throws runfiles::ConfigError naming the file when it exists but is unreadable or malformed.
std::optional<ExperimentRecord> ReadExperimentRecord(const std::filesystem::path& run_dir);

}  // namespace swarm::orchestrator
