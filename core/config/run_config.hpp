#pragma once
/// Run configuration: a scenario plus what to run (episodes, seed, policy), how the learned
/// policy learns and how the DDS runtime behaves. The YAML file has the sections `scenario`,
/// `run`, `learning` (optional), `runtime`, `security` (optional), `deployment` (optional) and
/// `hosts` (optional: a run on several hosts, core/config/hosts_config.hpp).

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/config/config_issue.hpp"
#include "core/config/hosts_config.hpp"
#include "core/config/learning_config.hpp"
#include "core/config/scenario_config.hpp"

namespace swarm::core::config {

/// Policies a robot agent can run (robot_agent/policy.hpp).
enum class PolicyKind {
  kConsensus,  ///< no correction: the Eq. 13 velocity alone
  kScripted,   ///< hand-written avoidance rule
  kOrca,       ///< ORCA (van den Berg et al. 2011) around the Eq. 13 velocity
  kBnlIds,     ///< learned BNL model explored with IDS (paper §V-B, §VI-D)
  kBnlTs,      ///< learned BNL model explored with Thompson sampling (BDQN)
  kDqn,        ///< the same network without posteriors, epsilon-greedy (reference learner)
};

/// "consensus", "scripted", "orca", "bnl-ids", "bnl-ts", "dqn"; nullopt otherwise.
std::optional<PolicyKind> PolicyKindFromName(std::string_view name);
std::string_view PolicyKindName(PolicyKind kind);
/// The names above, comma separated (for messages).
std::string_view PolicyKindNames();
/// True for the learned policies (they need the learner process or a checkpoint).
bool IsLearned(PolicyKind kind);

struct RunSettings {
  int episodes{1};        ///< > 0
  std::uint64_t seed{1};  ///< master seed of every random stream (core/math/rng.hpp)
  PolicyKind policy{PolicyKind::kConsensus};
};

enum class RuntimeMode {
  kLockstep,  ///< tick barrier: the world waits for every command (or its timeout)
  kRealtime,  ///< the world ticks on the wall clock at tick_hz
};

std::optional<RuntimeMode> RuntimeModeFromName(std::string_view name);
std::string_view RuntimeModeName(RuntimeMode mode);

/// Where a DDS run's sockets live (orchestrator/network_isolation.hpp).
enum class NetworkIsolation {
  kAuto,      ///< a private network namespace (loopback only) if the OS allows, else the host's,
              ///< announced in the log and metrics.json
  kRequired,  ///< a private network namespace or the run fails (exit 1)
  kOff,       ///< the host's network namespace (needed to reach other hosts)
};

std::optional<NetworkIsolation> NetworkIsolationFromName(std::string_view name);
std::string_view NetworkIsolationName(NetworkIsolation isolation);

/// DDS runtime settings (used by the nodes and the orchestrator; ignored by --transport inproc).
struct RuntimeConfig {
  RuntimeMode mode{RuntimeMode::kLockstep};
  double tick_hz{50.0};               ///< realtime only, > 0
  int command_timeout_ms{500};        ///< world waits this long for a command, then holds the last
  int neighbour_timeout_ms{200};      ///< agent waits this long for its neighbours' agent_state
  double discovery_timeout_s{120.0};  ///< give up if not everyone matched by then, > 0
  std::optional<int> domain_id;       ///< nullopt = "auto" (claimed per run); else 0..230
  NetworkIsolation network_isolation{NetworkIsolation::kAuto};
  /// Fault injection: outgoing DDS packets each process drops, per thousand (0..1000; 0 = none).
  int test_loss_per_mille{0};
};

/// Largest number of DDS participants per domain per host with unicast discovery (DDS.md).
inline constexpr int kMaxParticipants = 119;

/// Upper bounds that keep a run's files, timers and chrono conversions within range (exit 2
/// naming the field beyond them).
inline constexpr int kMaxEpisodes = 10'000'000;
inline constexpr int kMaxTimeoutMs = 3'600'000;       ///< command and neighbour timeouts, 1 h
inline constexpr double kMaxDiscoveryTimeoutS = 3600.0;
inline constexpr double kMaxTickHz = 100'000.0;

/// How a DDS run packs its robot agents into processes (robot_agent/agent_host_node.hpp): K robots
/// per `swarm-agent` process and DDS participant, robots 0..K-1 in the first, K..2K-1 in the
/// second and so on; the last process takes the rest. Results do not depend on K.
struct DeploymentConfig {
  int robots_per_process{1};  ///< K >= 1; 1 = one process per robot
};

inline constexpr int kMaxRobotsPerProcess = 100'000;

/// Agent processes for `robots` robots, K per process (the last may hold fewer).
inline int AgentProcessCount(int robots, const DeploymentConfig& deployment) {
  const int k = deployment.robots_per_process;
  return (robots + k - 1) / k;
}

/// The robots of one agent process: ids first_robot .. first_robot + robot_count - 1.
struct RobotRange {
  int first_robot{0};
  int robot_count{0};
};

/// Every agent process's robots, in process order: the packing rule of DeploymentConfig, which
/// the orchestrator's launch plan and the world's world_state shards share.
inline std::vector<RobotRange> AgentProcessRanges(int robots, const DeploymentConfig& deployment) {
  const int k = deployment.robots_per_process;
  std::vector<RobotRange> out;
  for (int first = 0; first < robots; first += k) {
    out.push_back({first, std::min(k, robots - first)});
  }
  return out;
}

/// Participants a run needs: world + one per agent process + orchestrator + learner + 2 spare.
inline int ParticipantCount(const ScenarioConfig& scenario, const DeploymentConfig& deployment) {
  return AgentProcessCount(RobotCount(scenario), deployment) + 5;
}

/// DDS Security (orchestrator/run_security.hpp): a per-run CA, one identity per process, signed
/// governance and permissions. Off by default; `--secure` turns it on.
struct SecurityConfig {
  bool enabled{false};
};

struct RunConfig {
  ScenarioConfig scenario;
  RunSettings run;
  LearningConfig learning;
  RuntimeConfig runtime;
  SecurityConfig security;
  DeploymentConfig deployment;
  HostsConfig hosts;
};

/// All problems of a run config, with paths "scenario.*", "run.*", "learning.*", "runtime.*",
/// "security.*", "deployment.*" and "hosts.*"; includes the participant limit (reported on
/// "scenario.formations").
ConfigIssues Validate(const RunConfig& config);
/// Validate without the participant limit: for the in-process transport, which has no DDS
/// participants.
ConfigIssues ValidateWithoutParticipantLimit(const RunConfig& config);

}  // namespace swarm::core::config
