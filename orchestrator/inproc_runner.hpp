#pragma once
/// The in-process transport (`swarm run --transport inproc`): the same World and RobotAgent logic
/// in one process, lockstep, no DDS. It feeds every agent exactly what a DDS agent receives:
/// world_state(k) and its in-neighbours' agent_state(k) (AgentStateFromSnapshot), and handles the
/// robots in ascending id order, so a DDS run in sync mode can reproduce it byte for byte.

#include <filesystem>
#include <optional>

#include "core/config/run_config.hpp"
#include "core/formation/metrics.hpp"

namespace swarm::orchestrator {

struct InprocOptions {
  bool write_trajectories{true};  ///< trajectories.csv (also skips keeping the rows in memory)
  bool write_episodes{true};      ///< episodes.csv
  std::uint64_t run_id{0};
};

struct InprocResult {
  core::formation::RunMetrics metrics;
  double wall_seconds{0.0};  ///< time spent in the episode loop
};

/// Runs config.run.episodes episodes with config.run.seed and config.run.policy. If out_dir is
/// given it must exist (or be creatable) and receives trajectories.csv and episodes.csv.
/// Throws std::invalid_argument for an invalid config, std::runtime_error for I/O failures.
InprocResult RunInproc(const core::config::RunConfig& config,
                       const std::optional<std::filesystem::path>& out_dir,
                       const InprocOptions& options = {});

}  // namespace swarm::orchestrator
