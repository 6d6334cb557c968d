// swarm-agent: one formation robot of a DDS run. Normally started by `swarm run`, which passes
// the resolved config, the robot id, the claimed domain id and the run id, and sets
// CYCLONEDDS_URI.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <optional>
#include <exception>
#include <iostream>

#include "cli/command_line.hpp"
#include "idl/files/config_loader.hpp"
#include "robot_agent/agent_node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swarm-agent: one robot agent of a bnl-swarm run over DDS"};
  std::string config_path;
  swarm::robot_agent::AgentNodeOptions options;
  app.add_option("--config", config_path, "resolved run config (YAML)")->required();
  app.add_option("--robot-id", options.robot_id, "formation robot id (0..n-1)")->required();
  app.add_option("--domain", options.domain_id, "DDS domain id")
      ->required()
      ->check(CLI::Range(0, 230));
  app.add_option("--run-id", options.run_id, "run id stamped into every sample")->required();
  app.add_option("--identities", options.identities,
                 "folder of the writer identities to trust (idl/provenance.hpp)")
      ->required();
  app.add_flag("--rejoin", options.rejoin, "join a run that is already ticking (after a restart)");
  app.add_flag("--frozen", options.frozen,
               "evaluate a frozen learned policy: greedy, no experience (swarm eval)");
  swarm::cli::Decorate(&app, "swarm-agent", swarm::cli::ExitStatusFooter());
  if (const std::optional<int> code = swarm::cli::Parse(&app, "swarm-agent", argc, argv)) {
    return *code;
  }
  try {
    const swarm::core::config::RunConfig config = swarm::runfiles::LoadRunConfig(config_path);
    return swarm::robot_agent::RunAgentNode(config, options);
  } catch (const swarm::runfiles::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("swarm-agent {}: {}", options.robot_id, e.what());
    return 1;
  }
}
