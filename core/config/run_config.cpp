#include "core/config/run_config.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "core/config/field_check.hpp"
#include "core/config/run_schema.hpp"

namespace swarm::core::config {

std::optional<PolicyKind> PolicyKindFromName(std::string_view name) {
  for (PolicyKind k : kPolicyKinds) {
    if (PolicyKindName(k) == name) return k;
  }
  return std::nullopt;
}

std::string_view PolicyKindName(PolicyKind kind) {
  switch (kind) {
    case PolicyKind::kConsensus:
      return "consensus";
    case PolicyKind::kScripted:
      return "scripted";
    case PolicyKind::kOrca:
      return "orca";
    case PolicyKind::kBnlIds:
      return "bnl-ids";
    case PolicyKind::kBnlTs:
      return "bnl-ts";
    case PolicyKind::kDqn:
      return "dqn";
  }
  return "consensus";
}

std::string_view PolicyKindNames() { return "consensus, scripted, orca, bnl-ids, bnl-ts, dqn"; }

bool IsLearned(PolicyKind kind) {
  return kind == PolicyKind::kBnlIds || kind == PolicyKind::kBnlTs || kind == PolicyKind::kDqn;
}

std::optional<RuntimeMode> RuntimeModeFromName(std::string_view name) {
  if (name == "lockstep") return RuntimeMode::kLockstep;
  if (name == "realtime") return RuntimeMode::kRealtime;
  return std::nullopt;
}

std::string_view RuntimeModeName(RuntimeMode mode) {
  return mode == RuntimeMode::kRealtime ? "realtime" : "lockstep";
}

std::optional<NetworkIsolation> NetworkIsolationFromName(std::string_view name) {
  if (name == "auto") return NetworkIsolation::kAuto;
  if (name == "required") return NetworkIsolation::kRequired;
  if (name == "off") return NetworkIsolation::kOff;
  return std::nullopt;
}

std::string_view NetworkIsolationName(NetworkIsolation isolation) {
  switch (isolation) {
    case NetworkIsolation::kAuto:
      return "auto";
    case NetworkIsolation::kRequired:
      return "required";
    case NetworkIsolation::kOff:
      return "off";
  }
  return "auto";
}

ConfigIssues Validate(const RunConfig& c) {
  ConfigIssues issues = ValidateWithoutParticipantLimit(c);
  // (A robots_per_process below 1 is reported above and has no participant count.)
  const int participants =
      c.deployment.robots_per_process >= 1 ? ParticipantCount(c.scenario, c.deployment) : 0;
  if (participants > kMaxParticipants) {
    issues.push_back(
        {"scenario.formations",
         std::to_string(RobotCount(c.scenario)) + " robots need " + std::to_string(participants) +
             " DDS participants (world + agent processes + orchestrator + learner + 2), more than "
             "the " + std::to_string(kMaxParticipants) +
             " unicast discovery allows; pack robots with deployment.robots_per_process"});
  }
  return issues;
}

ConfigIssues ValidateWithoutParticipantLimit(const RunConfig& c) {
  ConfigIssues issues = Validate(c.scenario, "scenario.");
  for (const ConfigIssues& more :
       {CheckFields(c.run, "run."), Validate(c.learning), CheckFields(c.runtime, "runtime."),
        CheckFields(c.security, "security."), CheckFields(c.deployment, "deployment."),
        CheckFields(c.hosts, "hosts."),
        ValidateHosts(c.hosts, RobotCount(c.scenario), c.deployment.robots_per_process)}) {
    issues.insert(issues.end(), more.begin(), more.end());
  }
  // A closed threat gate drives the zero correction, which the action set must hold.
  const ActionSetConfig& a = c.scenario.actions;
  auto has_zero = [](const std::vector<double>& v) {
    return std::find(v.begin(), v.end(), 0.0) != v.end();
  };
  if (c.learning.threat_gate.enabled &&
      !(has_zero(a.speed_deltas_mps) && has_zero(a.heading_deltas_rad))) {
    issues.push_back({"learning.threat_gate.enabled",
                      "needs the zero correction: scenario.actions.speed_deltas_mps and "
                      "heading_deltas_rad must both contain 0"});
  }
  // An agent must give up on a neighbour before the world gives up on the agent.
  const RuntimeConfig& r = c.runtime;
  if (r.neighbour_timeout_ms >= r.command_timeout_ms) {
    issues.push_back(
        {"runtime.neighbour_timeout_ms",
         "must be < runtime.command_timeout_ms (" + std::to_string(r.command_timeout_ms) + ")"});
  }
  // The run's private network namespace holds this machine's processes only.
  if (IsMultiHost(c.hosts) && r.network_isolation == NetworkIsolation::kRequired) {
    issues.push_back({"runtime.network_isolation",
                      "required cannot apply to a run on several hosts (hosts.machines): its "
                      "processes must reach the other hosts; use auto or off"});
  }
  return issues;
}

}  // namespace swarm::core::config
