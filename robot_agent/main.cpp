// swarm-agent: the agents of one or more consecutive formation robots of a DDS run, on one DDS
// participant (robot_agent/agent_host_node.hpp). Normally started by `swarm run`, which passes the
// resolved config, the first robot id and the robot count, the claimed domain id and the run
// id, and sets CYCLONEDDS_URI.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "cli/command_line.hpp"
#include "idl/files/config_loader.hpp"
#include "idl/files/process_failure.hpp"
#include "robot_agent/agent_host_node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swarm-agent: the robot agents of one process of a bnl-swarm run over DDS"};
  std::string config_path;
  swarm::robot_agent::AgentHostOptions options;
  app.add_option("--config", config_path, "resolved run config (YAML)")->required();
  app.add_option("--robot-id", options.first_robot,
                 "formation robot id (0..n-1) of the first robot of this process")
      ->required();
  app.add_option("--robots", options.robot_count,
                 "robots of this process: --robot-id .. --robot-id + ROBOTS - 1 (default 1)")
      ->check(CLI::PositiveNumber);
  app.add_option("--domain", options.domain_id, "DDS domain id")
      ->required()
      ->check(CLI::Range(0, 230));
  app.add_option("--run-id", options.run_id, "run id stamped into every sample")->required();
  app.add_option("--identities", options.identities,
                 "folder of the writer identities to trust (idl/provenance.hpp)")
      ->required();
  app.add_option("--progress", options.progress,
                 "file of the newest tick answered, for the hung-agent watch "
                 "(idl/files/agent_progress.hpp); none by default");
  app.add_flag("--rejoin", options.rejoin, "join a run that is already ticking (after a restart)");
  app.add_option("--resume-from", options.resume_from,
                 "a resumed run's training checkpoint: the robots' rank-one updates to absorb");
  app.add_flag("--frozen", options.frozen,
               "evaluate a frozen learned policy: greedy, no experience (swarm eval)");
  swarm::cli::Decorate(&app, "swarm-agent",
                       swarm::cli::ExitStatusFooter({swarm::cli::kExitCannotWriteHelp}));
  if (const std::optional<int> code = swarm::cli::Parse(&app, "swarm-agent", argc, argv)) {
    return *code;
  }
  try {
    const swarm::core::config::RunConfig config = swarm::runfiles::LoadRunConfig(config_path);
    const int robots = swarm::core::config::RobotCount(config.scenario);
    if (options.first_robot < 0 || options.first_robot + options.robot_count > robots) {
      throw swarm::runfiles::ConfigError(
          "command line", "--robot-id",
          "robots " + std::to_string(options.first_robot) + " .. " +
              std::to_string(options.first_robot + options.robot_count - 1) +
              " are not all in the scenario (robots 0 .. " + std::to_string(robots - 1) + ")");
    }
    return swarm::robot_agent::RunAgentHost(config, options);
  } catch (const swarm::runfiles::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("swarm-agent {}: {}", options.first_robot, e.what());
    return swarm::runfiles::FailureExitStatus(
        "swarm-agent " + std::to_string(options.first_robot), e);
  }
}
