#include "orchestrator/config_explain.hpp"

#include <algorithm>
#include <vector>

#include "core/control/graph.hpp"
#include "idl/files/config_loader.hpp"

namespace swarm::orchestrator {
namespace {

std::string Counted(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// "complete graph", or "ring and chain graphs" when the formations differ.
std::string Graphs(const core::config::ScenarioConfig& scenario) {
  std::vector<std::string> names;
  for (const core::config::FormationConfig& f : scenario.formations) {
    const std::string name(core::control::TopologyName(f.topology));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " and " : ", ";
    out += names[i];
  }
  return out + (names.size() == 1 ? " graph" : " graphs");
}

std::string Obstacles(const core::config::ScenarioConfig& scenario) {
  std::string out =
      Counted(static_cast<std::size_t>(scenario.obstacles.count), "obstacle", "obstacles");
  if (!scenario.obstacle_mix.empty()) {
    return out + " (a mix of " + std::to_string(scenario.obstacle_mix.size()) + " patterns)";
  }
  if (scenario.obstacles.count == 0) return out;
  return out + " (" + std::string(core::config::ObstaclePatternName(scenario.obstacles.pattern)) +
         ")";
}

// "; on 3 hosts (world on h1)" for a run with hosts:, else "".
std::string Hosts(const core::config::HostsConfig& hosts) {
  if (!core::config::IsMultiHost(hosts)) return "";
  std::string out = "; on ";
  out += Counted(hosts.machines.size(), "host", "hosts");
  out += " (world on ";
  out += hosts.world;
  out += ")";
  return out;
}

}  // namespace

std::string ConfigSummaryLine(const core::config::RunConfig& config) {
  const core::config::ScenarioConfig& s = config.scenario;
  return Counted(static_cast<std::size_t>(core::config::RobotCount(s)), "robot", "robots") +
         " in " + Counted(s.formations.size(), "formation", "formations") + " (" + Graphs(s) +
         "), " + Obstacles(s) + ", " +
         Counted(s.static_boxes.size(), "static box", "static boxes") + "; " +
         Counted(static_cast<std::size_t>(config.run.episodes), "episode", "episodes") +
         " of policy " + std::string(core::config::PolicyKindName(config.run.policy)) + ", seed " +
         std::to_string(config.run.seed) + Hosts(config.hosts);
}

std::string ExplainConfig(const core::config::RunConfig& config, const std::string& source_yaml) {
  return runfiles::DumpRunConfigMarkingDefaults(config, source_yaml) +
         "# summary: " + ConfigSummaryLine(config) + "\n";
}

}  // namespace swarm::orchestrator
