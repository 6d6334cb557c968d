#pragma once
/// The processes of a DDS run: one world and one agent per formation robot, with their command
/// lines, environment (CYCLONEDDS_URI with the per-run config) and log files.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "orchestrator/supervisor.hpp"

namespace swarm::orchestrator {

struct LaunchParams {
  std::filesystem::path bin_dir;      ///< where swarm-world and swarm-agent are
  std::filesystem::path out_dir;      ///< run folder; logs go to out_dir/logs/<name>.log
  std::filesystem::path config_yaml;  ///< the resolved config the children load
  int domain_id{0};
  std::uint64_t run_id{0};
  std::int64_t launch_unix_ns{0};
  std::string cyclone_xml;  ///< CYCLONEDDS_URI content
};

/// World first, then agents 0..n-1 (restarted with --rejoin when they crash; the world is not
/// restarted: its state is the run).
std::vector<ProcessSpec> MakeLaunchPlan(const core::config::RunConfig& config,
                                        const LaunchParams& params);

/// DDS participants of the run as launched: world + agents + orchestrator.
int LaunchedParticipants(const core::config::RunConfig& config);

}  // namespace swarm::orchestrator
