#include "core/config/run_config.hpp"

#include <cmath>
#include <string>

namespace swarm::core::config {

namespace {

constexpr PolicyKind kAllPolicies[] = {PolicyKind::kConsensus, PolicyKind::kScripted,
                                       PolicyKind::kOrca,      PolicyKind::kBnlIds,
                                       PolicyKind::kBnlTs,     PolicyKind::kDqn};

}  // namespace

std::optional<PolicyKind> PolicyKindFromName(std::string_view name) {
  for (PolicyKind k : kAllPolicies) {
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
  ConfigIssues issues = Validate(c.scenario, "scenario.");
  auto require = [&issues](bool ok, const char* field, const std::string& message) {
    if (!ok) issues.push_back({field, message});
  };
  require(c.run.episodes > 0 && c.run.episodes <= kMaxEpisodes, "run.episodes",
          "must be in 1.." + std::to_string(kMaxEpisodes));
  const ConfigIssues learning = Validate(c.learning);
  issues.insert(issues.end(), learning.begin(), learning.end());
  const RuntimeConfig& r = c.runtime;
  require(std::isfinite(r.tick_hz) && r.tick_hz > 0.0 && r.tick_hz <= kMaxTickHz,
          "runtime.tick_hz", "must be in (0, 100000]");
  require(r.command_timeout_ms > 0 && r.command_timeout_ms <= kMaxTimeoutMs,
          "runtime.command_timeout_ms", "must be in 1..3600000");
  require(r.neighbour_timeout_ms > 0 && r.neighbour_timeout_ms <= kMaxTimeoutMs,
          "runtime.neighbour_timeout_ms", "must be in 1..3600000");
  // An agent must give up on a neighbour before the world gives up on the agent.
  require(r.neighbour_timeout_ms < r.command_timeout_ms, "runtime.neighbour_timeout_ms",
          "must be < runtime.command_timeout_ms (" + std::to_string(r.command_timeout_ms) + ")");
  require(std::isfinite(r.discovery_timeout_s) && r.discovery_timeout_s > 0.0 &&
              r.discovery_timeout_s <= kMaxDiscoveryTimeoutS,
          "runtime.discovery_timeout_s", "must be in (0, 3600]");
  require(r.test_loss_per_mille >= 0 && r.test_loss_per_mille <= 1000,
          "runtime.test_loss_per_mille", "must be in 0..1000");
  if (r.domain_id) {
    require(*r.domain_id >= 0 && *r.domain_id <= 230, "runtime.domain_id",
            "must be auto or in 0..230");
  }
  const int participants = ParticipantCount(c.scenario);
  require(participants <= kMaxParticipants, "scenario.formations",
          std::to_string(RobotCount(c.scenario)) + " robots need " + std::to_string(participants) +
              " DDS participants (world + agents + orchestrator + learner + 2), more than the " +
              std::to_string(kMaxParticipants) + " unicast discovery allows");
  return issues;
}

}  // namespace swarm::core::config
