#pragma once
/// Task metrics, computed from world snapshots only (so every process that sees the snapshots,
/// in-process or over DDS, gets the same numbers).

#include <cstdint>
#include <span>
#include <vector>

#include "core/formation/layout.hpp"
#include "core/formation/separation_sweep.hpp"
#include "core/formation/types.hpp"

namespace swarm::core::formation {

/// Mean over all formation edges (a_ij > 0) of ||(p_i - p_j) - d_ij|| [m]; 0 without edges.
double FormationError(const ScenarioLayout& layout, const WorldSnapshot& snapshot);

/// Smallest disc clearance ||p_i - p_j|| - r_i - r_j [m] between a formation robot and any
/// other body; +infinity if there is only one body.
double MinSeparation(const WorldSnapshot& snapshot);

struct EpisodeResult {
  int episode{0};
  EpisodeEnd end{EpisodeEnd::kNone};
  int ticks{0};                         ///< steps taken (the final snapshot's tick)
  double time_to_goal_s{0.0};           ///< ticks * dt on success, else 0
  double mean_formation_error_m{0.0};   ///< over all snapshots of the episode
  double final_formation_error_m{0.0};  ///< at the final snapshot
  double min_separation_m{0.0};         ///< over all snapshots
  int collisions{0};                    ///< robots collided in the final snapshot
  std::uint32_t held_commands{0};
  double mean_return{0.0};  ///< summed reward per robot, mean over robots
  std::uint32_t policy_version{0};  ///< model version the episode was played with (smallest)
};

struct RunMetrics {
  int episodes{0};
  double success_rate{0.0};
  double collision_rate{0.0};
  double timeout_rate{0.0};
  double mean_time_to_goal_s{0.0};     ///< over successful episodes (NaN if none)
  double mean_formation_error_m{0.0};  ///< mean of the episodes' means
  double min_separation_m{0.0};        ///< min over episodes
  std::int64_t ticks{0};               ///< total steps over all episodes
  std::uint64_t held_commands{0};
  double mean_return{0.0};
};

/// Aggregates episode results one at a time, in constant memory (a run streams its episodes to
/// disk and keeps only this).
class MetricsAccumulator {
 public:
  void Add(const EpisodeResult& e);
  /// The aggregate of the episodes added so far (none: all zero, mean_time_to_goal_s NaN).
  RunMetrics Result() const;

 private:
  int episodes_{0};
  int success_{0};
  int collision_{0};
  int timeout_{0};
  double time_to_goal_s_{0.0};
  double formation_error_m_{0.0};
  double return_{0.0};
  double min_separation_m_{0.0};
  std::int64_t ticks_{0};
  std::uint64_t held_commands_{0};
};

/// Aggregates episode results (empty input: all zero).
RunMetrics Aggregate(std::span<const EpisodeResult> episodes);

/// Accumulates one episode from its snapshots, in tick order.
class EpisodeAccumulator {
 public:
  EpisodeAccumulator(const ScenarioLayout& layout, double dt_s);
  /// Starts over for a new episode.
  void Reset(int episode);
  /// Adds snapshot k (first call: tick 0).
  void Add(const WorldSnapshot& snapshot);
  /// Result so far (final once a snapshot with end != kNone was added).
  EpisodeResult Result() const;

 private:
  ScenarioLayout layout_;
  double dt_s_;
  EpisodeResult result_;
  double formation_error_sum_m_{0.0};
  int snapshots_{0};
  std::vector<double> returns_;
  SeparationSweep separation_;  ///< MinSeparation per snapshot without visiting every pair
};

}  // namespace swarm::core::formation
