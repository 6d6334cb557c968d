#pragma once
/// The end-of-run summary that `swarm run` and `swarm eval` print when they finish and that
/// `swarm report RUN_DIR` prints for any finished run folder. It is made from the metrics.json
/// object only (orchestrator/report.hpp, docs/run_folder.md), so both print the same table.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace swarm::orchestrator {

/// A folder that holds no finished run (no readable metrics.json with the task metrics).
/// what() is one line naming the folder and what is missing.
class NotAFinishedRun : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The summary table, one figure a line: success, collision and timeout rates as percentages
/// with counts ("45.0 %  (9 of 20)"), mean time to goal [s], mean formation error [m], minimum
/// separation [m] and ticks/s; restarts, held commands and dropped samples only when non-zero;
/// a note when the run was interrupted; and, when every episode of a `consensus` run collided,
/// a note that consensus (Eq. 13) alone does not avoid obstacles, naming the policies that do.
/// `metrics` is a metrics.json object (throws nlohmann::json::exception when a task metric is
/// missing or mistyped); the provenance keys are optional (run folders from before them).
std::string FormatRunSummary(const nlohmann::json& metrics);

/// RUN_DIR/metrics.json, parsed and checked to hold the task metrics. Throws NotAFinishedRun.
nlohmann::json ReadFinishedRunMetrics(const std::filesystem::path& run_dir);

}  // namespace swarm::orchestrator
