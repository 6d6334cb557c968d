#pragma once
/// The schema of a whole run config (RunConfig: sections `scenario`, `run`, `learning`,
/// `runtime`, `security`, `deployment`, `hosts`): every field declared once with key, unit, range and
/// meaning (core/config/field_info.hpp says how it is used). Include this header for the whole
/// schema.
/// Cross-field rules (neighbour vs command timeout, the participant limit) stay in Validate
/// (run_config.cpp).

#include <limits>

#include "core/config/field_info.hpp"
#include "core/config/learning_schema.hpp"
#include "core/config/run_config.hpp"
#include "core/config/scenario_schema.hpp"

namespace swarm::core::config {

inline constexpr PolicyKind kPolicyKinds[] = {PolicyKind::kConsensus, PolicyKind::kScripted,
                                              PolicyKind::kOrca,      PolicyKind::kBnlIds,
                                              PolicyKind::kBnlTs,     PolicyKind::kDqn};
inline constexpr EnumSpec<PolicyKind> kPolicyKindSpec{PolicyKindFromName, PolicyKindName,
                                                      kPolicyKinds};
inline constexpr RuntimeMode kRuntimeModes[] = {RuntimeMode::kLockstep, RuntimeMode::kRealtime};
inline constexpr EnumSpec<RuntimeMode> kRuntimeModeSpec{RuntimeModeFromName, RuntimeModeName,
                                                        kRuntimeModes};
inline constexpr NetworkIsolation kNetworkIsolations[] = {
    NetworkIsolation::kAuto, NetworkIsolation::kRequired, NetworkIsolation::kOff};
inline constexpr EnumSpec<NetworkIsolation> kNetworkIsolationSpec{
    NetworkIsolationFromName, NetworkIsolationName, kNetworkIsolations};

template <ConfigOf<RunSettings> S, typename V>
void VisitFields(S& r, V& v) {
  v.Field(r.episodes, {"episodes", "", Closed(1, kMaxEpisodes), "episodes to run"});
  v.Field(r.seed, {"seed", "", Closed(0, std::numeric_limits<double>::infinity()),
                   "master seed of every random stream (0 .. 2^64 - 1)"});
  v.Enum(r.policy, Plain("policy", "the robots' policy (robot_agent/policy.hpp)"), kPolicyKindSpec);
}

template <ConfigOf<RuntimeConfig> S, typename V>
void VisitFields(S& r, V& v) {
  v.Enum(r.mode,
         Plain("mode",
               "lockstep: the world waits for every command (or its timeout); "
               "realtime: it ticks on the wall clock at tick_hz"),
         kRuntimeModeSpec);
  v.Field(r.tick_hz, {"tick_hz", "Hz", Positive(kMaxTickHz), "realtime only: tick rate"});
  v.Field(r.command_timeout_ms, {"command_timeout_ms", "ms", Closed(1, kMaxTimeoutMs),
                                 "the world waits this long for a command, then holds the last"});
  v.Field(r.neighbour_timeout_ms,
          {"neighbour_timeout_ms", "ms", Closed(1, kMaxTimeoutMs),
           "an agent waits this long for its neighbours' state; < command_timeout_ms"});
  v.Field(r.discovery_timeout_s, {"discovery_timeout_s", "s", Positive(kMaxDiscoveryTimeoutS),
                                  "give up if not every process matched by then"});
  v.Field(r.domain_id,
          {"domain_id", "", Closed(0, 230), "DDS domain: auto (claimed per run) or a fixed id"});
  v.Enum(r.network_isolation,
         Plain("network_isolation",
               "auto: a private network namespace if the OS allows; "
               "required: or fail; off: the host's network"),
         kNetworkIsolationSpec);
  v.Field(r.test_loss_per_mille, {"test_loss_per_mille", "per mille", Closed(0, 1000),
                                  "fault injection: outgoing DDS packets each process drops"});
}

template <ConfigOf<SecurityConfig> S, typename V>
void VisitFields(S& s, V& v) {
  v.Field(s.enabled, Plain("enabled", "DDS Security: a per-run CA, one identity per process, "
                                      "signed governance and permissions"));
}

template <ConfigOf<DeploymentConfig> S, typename V>
void VisitFields(S& d, V& v) {
  v.Field(d.robots_per_process,
          {"robots_per_process", "", Closed(1, kMaxRobotsPerProcess),
           "robot agents per swarm-agent process and DDS participant (the last takes the rest)"});
}

inline constexpr HostLauncher kHostLaunchers[] = {HostLauncher::kLocal, HostLauncher::kSsh,
                                                  HostLauncher::kNetns};
inline constexpr EnumSpec<HostLauncher> kHostLauncherSpec{HostLauncherFromName, HostLauncherName,
                                                          kHostLaunchers};

template <ConfigOf<HostConfig> S, typename V>
void VisitFields(S& h, V& v) {
  v.Field(h.name, Plain("name", "the host's name, as world, learner and messages give it")
                      .NonEmpty()
                      .Required());
  v.Field(h.address, Plain("address", "its IPv4 address: DDS binds to it, and every host lists "
                                      "it as a discovery peer")
                         .Required());
  v.Enum(h.launcher,
         Plain("launcher", "local: the orchestrator's own machine (exactly one); ssh: another "
                           "machine; netns: a network namespace here (tests)"),
         kHostLauncherSpec);
  v.Field(h.target, Plain("target", "ssh: [user@]machine; netns: the namespace; local: empty"));
  v.Field(h.robots, {"robots", "", Closed(0, std::numeric_limits<int>::max()),
                     "robot ids (scenario order, from 0) whose agents run here"});
}

template <ConfigOf<HostsConfig> S, typename V>
void VisitFields(S& h, V& v) {
  v.Field(h.world, Plain("world", "the host of the world"));
  v.Field(h.learner, Plain("learner", "the host of the learner; empty: the world's"));
  v.StructList(h.machines, Plain("machines", "the hosts; empty: this machine alone, loopback")
                               .Flow());
}

template <ConfigOf<RunConfig> S, typename V>
void VisitFields(S& c, V& v) {
  v.Struct(c.scenario, Plain("scenario", "the task: world, formations, obstacles").Required());
  v.Struct(c.run, Plain("run", "what to run: episodes, seed, policy"));
  v.Struct(c.learning, Plain("learning", "the learned policy and its central learner"));
  v.Struct(c.runtime, Plain("runtime", "DDS runtime (ignored by --transport inproc)"));
  v.Struct(c.security, Plain("security", "DDS Security (also --secure; --transport dds only)"));
  v.Struct(c.deployment,
           Plain("deployment", "how the robot agents are packed into processes (DDS only)"));
  v.Struct(c.hosts, Plain("hosts", "a run on several hosts: where world, learner and robots run "
                                   "(DDS only)"));
}

}  // namespace swarm::core::config
