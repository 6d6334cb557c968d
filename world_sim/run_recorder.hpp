#pragma once
/// Collects a run's snapshots into trajectory rows and per-episode results and streams them into
/// the run folder files trajectories.csv and episodes.csv (DESIGN.md §5), and the applied
/// commands into decisions.csv, episode by episode. Works from snapshots and commands only, so
/// the in-process runner and the DDS world produce byte-identical files.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/config/scenario_config.hpp"
#include "core/formation/metrics.hpp"
#include "core/formation/types.hpp"
#include "world_sim/result_files.hpp"

namespace swarm::world_sim {

/// Exact header of trajectories.csv.
inline constexpr const char* kTrajectoriesHeader = "episode,tick,robot_id,kind,x,y,vx,vy,heading";
/// Header of episodes.csv.
inline constexpr const char* kEpisodesHeader =
    "episode,end,ticks,time_to_goal_s,mean_formation_error_m,final_formation_error_m,"
    "min_separation_m,collisions,held_commands,mean_return,policy_version";

/// Header of decisions.csv (learned policies only): for every command the world applied, the
/// discrete action the robot's agent chose at that tick and the epistemic uncertainty zeta of
/// that choice (core/formation/types.hpp Command::zeta; empty when NaN), then its exploration
/// record: explored (1: the exploration rule left the greedy action, 0: it did not, empty: no
/// learned decision), rho2, noise_variance and ratio (Command::explored and after; empty when
/// NaN), then the epistemic gate (Command::epistemic_gate: 1 closed, the robot handed over and
/// action is -1 for ORCA; 0 open; empty: not judged). Ticks with a missing (held) command have
/// no row.
inline constexpr const char* kDecisionsHeader =
    "episode,tick,robot_id,action,zeta,explored,rho2,noise_variance,ratio,gate";
/// Fields of a decisions.csv row (the header's).
inline constexpr std::size_t kDecisionsFields = 10;

/// One trajectories.csv line (without newline) per body of a snapshot; kind is "robot" or
/// "obstacle", numbers in the shortest form that reads back exactly (std::to_chars), so identical
/// doubles give identical text.
std::string TrajectoryRow(const core::formation::WorldSnapshot& snapshot,
                          const core::formation::BodyState& body);
/// TrajectoryRow appended to *out (no temporary string: the recorder's per-tick path).
void AppendTrajectoryRow(std::string* out, const core::formation::WorldSnapshot& snapshot,
                         const core::formation::BodyState& body);

/// "none", "success", "collision", "timeout".
const char* EpisodeEndName(core::formation::EpisodeEnd end);

/// Header of logs/episode_times.csv: when each episode ended, in seconds of the run's episode
/// loop (not part of the results that must equal across transports; it is for learning curves
/// against wall time).
inline constexpr const char* kEpisodeTimesHeader = "episode,wall_seconds";

/// One episodes.csv line (without newline), numbers as in TrajectoryRow.
std::string EpisodeRow(const core::formation::EpisodeResult& e);
/// One decisions.csv line (without newline) for command `c` of episode `episode`.
std::string DecisionRow(int episode, const core::formation::Command& c);
/// DecisionRow appended to *out.
void AppendDecisionRow(std::string* out, int episode, const core::formation::Command& c);
/// One logs/episode_times.csv line (without newline).
std::string EpisodeTimeRow(int episode, double wall_seconds);

/// Reads an episodes.csv back (as WriteEpisodesCsv writes it; a resumed run's file holds every
/// episode of the run), so a run's metrics can be rebuilt from disk. Throws std::runtime_error
/// naming the file and line for a missing file, another header or a malformed row.
std::vector<core::formation::EpisodeResult> ReadEpisodesCsv(const std::filesystem::path& path);

/// Where a RunRecorder streams its results (result_files.hpp); an unset path is not written.
struct RecorderFiles {
  std::optional<std::filesystem::path> trajectories;  ///< trajectories.csv
  std::optional<std::filesystem::path> episodes;      ///< episodes.csv
  bool append{false};                                 ///< extend existing files (resume, recovery)
  std::optional<std::filesystem::path> decisions{};   ///< decisions.csv (learned policies)
};

class RunRecorder {
 public:
  /// Opens the files (throws runfiles::WriteError if one cannot be opened). Without files it
  /// keeps only the aggregate (tests, benchmarks).
  explicit RunRecorder(const core::config::ScenarioConfig& scenario, const RecorderFiles& files = {});

  /// Adds snapshot k of the current episode. A snapshot with tick 0 starts a new episode (an
  /// unfinished previous one is closed as it stands); a snapshot with end != kNone closes it,
  /// and a closed episode's rows go to the files at once (flushed). Throws std::invalid_argument
  /// if ticks of one episode are not consecutive, runfiles::WriteError if a file write fails
  /// (then none of the episode's rows stays in any file, and it is not counted as closed).
  void Record(const core::formation::WorldSnapshot& snapshot);

  /// The commands applied at the tick of the last recorded snapshot (call before that step's
  /// snapshot is recorded), in robot id order; their rows go to decisions.csv with the episode's
  /// other rows. Throws std::invalid_argument if no episode is open or a command is for another
  /// tick. Without a decisions file it does nothing.
  void RecordCommands(std::span<const core::formation::Command> commands);

  /// Closes the current episode if it has not ended (e.g. a run stopped early); no-op otherwise.
  /// Throws runfiles::WriteError as Record does.
  void EndEpisode();

  /// Episodes closed so far, and the last one (valid once EpisodesClosed() > 0).
  int EpisodesClosed() const { return metrics_.Result().episodes; }
  const core::formation::EpisodeResult& LastEpisode() const { return last_; }
  /// Aggregate of the closed episodes (constant memory).
  core::formation::RunMetrics Metrics() const { return metrics_.Result(); }

 private:
  void Close();

  core::formation::EpisodeAccumulator accumulator_;
  core::formation::MetricsAccumulator metrics_;
  core::formation::EpisodeResult last_;
  bool episode_open_{false};
  int last_tick_{-1};
  int accumulator_episode_{0};  ///< episode number of the open episode
  std::string trajectory_rows_;  ///< the open episode's rows, each ending in '\n'
  std::string decision_rows_;    ///< likewise for decisions.csv
  std::optional<CsvAppender> trajectories_;
  std::optional<CsvAppender> episodes_;
  std::optional<CsvAppender> decisions_;
};

}  // namespace swarm::world_sim
