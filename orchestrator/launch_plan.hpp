#pragma once
/// The processes of a DDS run: one world, one agent per formation robot and, for a learned
/// policy, the central learner, with their command lines, environment (CYCLONEDDS_URI with the
/// per-run config) and log files.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "orchestrator/supervisor.hpp"

namespace swarm::orchestrator {

struct LaunchParams {
  std::filesystem::path bin_dir;      ///< where swarm-world, swarm-agent, swarm-learner are
  std::filesystem::path out_dir;      ///< run folder; logs go to out_dir/logs/<name>.log
  std::filesystem::path config_yaml;  ///< the resolved config the children load
  int domain_id{0};
  std::uint64_t run_id{0};
  std::int64_t launch_unix_ns{0};
  /// CYCLONEDDS_URI of each process, by process name ("world", "agent_<i>", "learner"): one
  /// text for all, or one per process when each has its own DDS Security identity.
  std::map<std::string, std::string> cyclone_xml;
  /// A resumed run: the world starts at first_episode and appends; the learner resumes.
  int first_episode{0};
  bool resume{false};
  /// Evaluation: agents act frozen and the learner serves this checkpoint.
  std::filesystem::path serve_checkpoint;
};

/// World first (restarted with --recover when it crashes: it continues at the first episode
/// missing from episodes.csv), then agents 0..n-1 (restarted with --rejoin), then the learner
/// if the policy learns (restarted with --resume: it continues from its last checkpoint). The
/// learner is required (the run cannot learn, or serve an evaluated policy, without it); an
/// agent is not (the world holds a robot whose agent stays down).
std::vector<ProcessSpec> MakeLaunchPlan(const core::config::RunConfig& config,
                                        const LaunchParams& params);

/// Index of the learner in the plan, or -1 if the run has none.
int LearnerIndex(const core::config::RunConfig& config);

/// Index of the world, and of robot `robot_id`'s agent, in the plan.
inline constexpr int kWorldIndex = 0;
inline int AgentIndex(int robot_id) { return 1 + robot_id; }

/// DDS participants of the run as launched: world + agents + learner (if any) + orchestrator.
int LaunchedParticipants(const core::config::RunConfig& config);

}  // namespace swarm::orchestrator
