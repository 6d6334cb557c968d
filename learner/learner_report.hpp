#pragma once
/// What the learner process reports to the orchestrator when it ends: its counters, written as
/// JSON to <run>/logs/learner_stats.json (atomically, after its final checkpoints) and folded into
/// metrics.json. The file carries the run id of the run that wrote it, so a file left by an
/// earlier run (or an earlier `swarm run --resume` of the same folder) is refused, not reported.

#include <cstdint>
#include <filesystem>

#include "idl/files/sample_drops.hpp"
#include "learner/learner.hpp"

namespace swarm::learner {

struct LearnerReport {
  LearnerStats stats;
  std::uint32_t final_version{0};  ///< newest model version published
  int models{1};
  /// Samples refused (experience malformed or foreign, run_control foreign): the total and by
  /// reason (idl/files/sample_drops.hpp).
  std::uint64_t dropped_samples{0};
  runfiles::DropCounts dropped_by_reason;
  std::uint64_t checkpoints{0};      ///< checkpoints written
  bool resumed{false};               ///< started from a checkpoint
  std::int64_t resumed_at_episode{-1};
  std::uint64_t run_id{0};  ///< the run whose learner wrote it (DDS runs)
};

/// Writes the file atomically. Throws runfiles::WriteError naming the file and the reason.
void WriteLearnerReport(const LearnerReport& report, const std::filesystem::path& path);
/// Reads the report of run `run_id`. Throws std::runtime_error on I/O or parse failure, and for a
/// stale file: one written by another run.
LearnerReport ReadLearnerReport(const std::filesystem::path& path, std::uint64_t run_id);

}  // namespace swarm::learner
