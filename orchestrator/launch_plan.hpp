#pragma once
/// The processes of a DDS run: one world, one agent process per deployment.robots_per_process
/// robots (one per robot by default) and, for a learned policy, the central learner, with their
/// command lines, environment (CYCLONEDDS_URI with the per-run config) and log files; on a run
/// on several hosts (`hosts:`), each started through its host's launcher (host_launch.hpp).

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
  /// CYCLONEDDS_URI of each process, by process name ("world", AgentProcess::name, "learner"):
  /// one text for all, or one per process when each has its own DDS Security identity.
  std::map<std::string, std::string> cyclone_xml;
  /// A resumed run: the world starts at first_episode and appends; the learner resumes.
  int first_episode{0};
  bool resume{false};
  /// Evaluation: agents act frozen and the learner serves this checkpoint.
  std::filesystem::path serve_checkpoint;
};

/// One swarm-agent process: robots first_robot .. first_robot + robot_count - 1.
struct AgentProcess {
  int first_robot{0};
  int robot_count{1};
  /// "agent_<i>" for a process of one robot (as with one process per robot), else
  /// "agents_<first>-<last>": the log file and the DDS Security identity are named after it.
  std::string name;
};

/// The run's agent processes in robot order: deployment.robots_per_process robots each, the
/// last one the rest.
std::vector<AgentProcess> AgentProcesses(const core::config::RunConfig& config);

/// World first (restarted with --recover when it crashes: it continues at the first episode
/// missing from episodes.csv), then the agent processes in robot order (restarted with
/// --rejoin, all their robots together), then the learner if the policy learns (restarted with
/// --resume: it continues from its last checkpoint). The learner is required (the run cannot
/// learn, or serve an evaluated policy, without it); an agent process is not (the world holds
/// the robots of one that stays down).
std::vector<ProcessSpec> MakeLaunchPlan(const core::config::RunConfig& config,
                                        const LaunchParams& params);

/// The host (index in config.hosts.machines) a process runs on, by process name ("world",
/// "learner", "orchestrator" or an AgentProcess::name): the world and learner where hosts.world
/// and hosts.learner say, the orchestrator on the local host, an agent process with its robots.
/// -1 for a run without hosts or an unknown name.
int ProcessHost(const core::config::RunConfig& config, const std::string& process_name);

/// Index of the learner in the plan, or -1 if the run has none.
int LearnerIndex(const core::config::RunConfig& config);

/// Index of the world, and of the agent process of robot `robot_id`, in the plan.
inline constexpr int kWorldIndex = 0;
inline int AgentIndex(const core::config::RunConfig& config, int robot_id) {
  return 1 + robot_id / config.deployment.robots_per_process;
}

/// DDS participants of the run as launched: world + agent processes + learner (if any) +
/// orchestrator.
int LaunchedParticipants(const core::config::RunConfig& config);

}  // namespace swarm::orchestrator
