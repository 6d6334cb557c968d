#pragma once
/// The run report: metrics.json (DESIGN.md section 5 fields plus runtime figures) and the
/// trajectory plot of the run folder.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/formation/metrics.hpp"
#include "idl/files/sample_drops.hpp"
#include "learner/learner_report.hpp"
#include "orchestrator/provenance.hpp"

namespace swarm::orchestrator {

/// Figures only a DDS run has (measured by the world process, orchestrator/run_stats.hpp).
struct DdsFigures {
  int domain_id{0};
  double discovery_seconds{0.0};    ///< launch -> every participant matched [s]
  double tick_latency_p50_us{0.0};  ///< world_state(k) written -> last command(k) [us]
  double tick_latency_p99_us{0.0};
  double tick_latency_max_us{0.0};
  std::uint64_t held_commands{0};             ///< commands that timed out and were held
  std::uint64_t missed_neighbour_states{0};   ///< states left out of Eq. 13 (not in time)
  /// Liveness (world_sim/world_node.hpp): times an agent stopped answering, the robots still in
  /// safe hold at the end, and hung agents the orchestrator killed so they would be restarted.
  std::uint64_t unresponsive_events{0};
  std::uint64_t dropped_samples{0};  ///< refused as malformed or foreign (idl/provenance.hpp)
  runfiles::DropCounts dropped_by_reason;  ///< the same by reason (idl/files/sample_drops.hpp)
  std::uint64_t world_state_resends{0};  ///< see idl/files/run_stats.hpp
  std::vector<int> safe_hold_robots;
  int hung_agents_killed{0};
  std::string network_isolation;  ///< "private network namespace", or where and why not
  std::string security{"off"};    ///< DDS Security: "off", or what is on (run_security.hpp)
  double security_setup_seconds{0.0};  ///< making the CA, identities and signed documents [s]
  /// Handshakes the run's security plugins logged as failed (foreign or invalid identities).
  std::uint64_t security_handshake_failures{0};
  std::string mode;                           ///< lockstep | realtime
  std::uint32_t peak_world_state_readers{0};  ///< see idl/files/run_stats.hpp
  std::uint32_t peak_command_writers{0};
};

struct RunReport {
  core::formation::RunMetrics metrics;
  double ticks_per_second{0.0};  ///< metrics.ticks / time spent in the episode loop
  double wall_seconds{0.0};      ///< whole command, launch to report
  std::string transport;         ///< dds | inproc
  int processes{1};              ///< world + agents (dds) or 1 (inproc)
  int restarts{0};               ///< crashed processes restarted by the supervisor
  int world_restarts{0};         ///< of which the world (it continues at the next episode)
  /// SIGINT/SIGTERM ended the run early; the metrics cover the finished episodes.
  bool interrupted{false};
  /// Why the run failed (its exit status is then 1 or 3), in words, e.g. "world could not write
  /// its results (...): swarm-world: cannot write RUN/trajectories.csv: No space left on
  /// device"; empty when it did not. The metrics cover the finished episodes.
  std::string failure;
  std::string policy;            ///< the policy the robots ran
  /// Learning runs: the learner's counters (DDS: from logs/learner_stats.json) and how often
  /// the learner process was restarted.
  std::optional<learner::LearnerReport> learner;
  int learner_restarts{0};
  std::optional<DdsFigures> dds;
  Provenance provenance;
};

/// The metrics.json object (every key: docs/run_folder.md).
nlohmann::json MetricsJson(const RunReport& report);

/// Writes MetricsJson(report) atomically (a failed write leaves no partial file). Throws
/// runfiles::WriteError naming the file and the reason (idl/files/file_write.hpp).
void WriteMetricsJson(const RunReport& report, const std::filesystem::path& path);

/// Runs /usr/bin/python3 tools/SCRIPT ARGS... (the script looked up next to the build tree of
/// `exe_dir`, or in its install prefix's share/bnl-swarm/tools) when python3 and matplotlib are
/// available, logging to out_dir/logs/plot.log. Returns false (and leaves a note in that log) if
/// it could not or the script failed.
bool RunPlotScript(const std::filesystem::path& exe_dir, const std::filesystem::path& out_dir,
                   const std::string& script, const std::vector<std::string>& args);

/// Draws out_dir/plots/trajectories.png with tools/plot_trajectories.py when /usr/bin/python3
/// and matplotlib are available (script looked up next to the build tree of `exe_dir`).
/// Returns false (and leaves a note in out_dir/logs/plot.log) if it could not.
bool PlotTrajectories(const std::filesystem::path& exe_dir, const std::filesystem::path& out_dir);

/// Draws out_dir/plots/training_curves.png of a learning run (success rate and mean return per
/// robot over a trailing window of episodes, against episodes and wall time) from its
/// episodes.csv and logs/episode_times.csv, with `tools/plot_formation.py --run`, the script
/// that draws the formation experiment's curves. Returns false as PlotTrajectories does.
bool PlotTrainingCurves(const std::filesystem::path& exe_dir,
                        const std::filesystem::path& out_dir);

}  // namespace swarm::orchestrator
