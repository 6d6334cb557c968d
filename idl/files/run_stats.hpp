#pragma once
/// What the world process reports to the orchestrator of a DDS run: the task metrics of its
/// RunRecorder plus the runtime figures only the world can measure (tick rate, per-tick latency,
/// discovery time, counters). Written as JSON to <run>/logs/world_stats.json after every episode
/// (atomically), so a restarted world continues the counts of the one that died; the
/// orchestrator folds it into metrics.json (DESIGN.md section 5).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/formation/metrics.hpp"
#include "idl/files/sample_drops.hpp"

namespace swarm::runfiles {

struct WorldRunStats {
  core::formation::RunMetrics metrics;
  double loop_seconds{0.0};         ///< wall time of the episode loops [s], all world starts
  double ticks_per_second{0.0};     ///< metrics.ticks / loop_seconds
  double discovery_seconds{0.0};    ///< launch of the run -> readiness barrier passed [s]
  /// world_state(k) written -> last command(k) taken [us]: quantiles of latency_histogram_us
  /// (2.3 % resolution) and the exact maximum.
  double tick_latency_p50_us{0.0};
  double tick_latency_p99_us{0.0};
  double tick_latency_max_us{0.0};
  std::uint64_t held_commands{0};  ///< commands that timed out and were held, whole run
  /// In-neighbour states the agents did not have in time (left out of Eq. 13), whole run.
  std::uint64_t missed_neighbour_states{0};
  /// Most remote endpoints matched at once by the world's world_state writer (readers) and
  /// command reader (writers): agents (+ the orchestrator's monitor), never another run's.
  std::uint32_t peak_world_state_readers{0};
  std::uint32_t peak_command_writers{0};
  std::string mode;  ///< "lockstep" | "realtime"
  /// Bin counts of the tick latency histogram (core/math/log_histogram.hpp, 1 us to 1000 s,
  /// 50 bins per decade), kept across world restarts.
  std::vector<std::uint64_t> latency_histogram_us;
  std::uint32_t world_starts{1};  ///< 1 + restarts of the world process in this run
  /// Times a robot's agent stopped answering (world_node.hpp, liveness), and the robots still
  /// not answering when the run ended (in safe hold).
  std::uint64_t unresponsive_events{0};
  /// Samples refused as malformed or as from a writer not entitled to them (idl/provenance.hpp),
  /// by the world and, as their commands report, by the agents.
  std::uint64_t dropped_samples{0};
  runfiles::DropCounts dropped_by_reason;  ///< the same by reason (sample_drops.hpp)
  /// world_state samples written again because a live agent had not answered within
  /// kResendAfter (world_node.hpp: a lost sample Cyclone was not repairing).
  std::uint64_t world_state_resends{0};
  std::vector<int> unresponsive_at_end;
};

/// The task metrics as the JSON object of DESIGN.md section 5 (shared by logs/world_stats.json and
/// metrics.json). Values that are not finite (no successful episode: mean_time_to_goal_s; a single
/// body: min_separation_m) are written as null and read back as NaN / +infinity.
nlohmann::json RunMetricsToJson(const core::formation::RunMetrics& metrics);
/// Inverse of RunMetricsToJson. Throws nlohmann::json::exception on a missing or mistyped field.
core::formation::RunMetrics RunMetricsFromJson(const nlohmann::json& j);

/// Writes / reads the JSON file. Write: atomically, WriteError (file_write.hpp) on failure. Read:
/// std::runtime_error on I/O or parse failure.
void WriteWorldRunStats(const WorldRunStats& stats, const std::filesystem::path& path);
WorldRunStats ReadWorldRunStats(const std::filesystem::path& path);

}  // namespace swarm::runfiles
