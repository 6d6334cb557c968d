#pragma once
/// What the learner process reports to the orchestrator when it ends: its counters, written as
/// JSON to <run>/logs/learner_stats.json and folded into metrics.json.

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
};

/// Throw std::runtime_error on I/O or parse failure.
void WriteLearnerReport(const LearnerReport& report, const std::filesystem::path& path);
LearnerReport ReadLearnerReport(const std::filesystem::path& path);

}  // namespace swarm::learner
