// swarm-world: the world process of a DDS run. Normally started by `swarm run`, which passes the
// resolved config, the claimed domain id and the run id, and sets CYCLONEDDS_URI.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <optional>
#include <cstdint>
#include <exception>
#include <iostream>

#include "cli/command_line.hpp"
#include "idl/files/config_loader.hpp"
#include "idl/files/process_failure.hpp"
#include "world_sim/world_node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swarm-world: the authoritative world of a bnl-swarm run over DDS"};
  std::string config_path;
  swarm::world_sim::WorldNodeOptions options;
  app.add_option("--config", config_path, "resolved run config (YAML)")->required();
  app.add_option("--out", options.out_dir, "run folder (exists)")->required();
  app.add_option("--domain", options.domain_id, "DDS domain id")
      ->required()
      ->check(CLI::Range(0, 230));
  app.add_option("--run-id", options.run_id, "run id stamped into every sample")->required();
  app.add_option("--identities", options.identities,
                 "folder of the writer identities to trust (idl/provenance.hpp)")
      ->required();
  app.add_option("--launch-ns", options.launch_unix_ns,
                 "Unix time [ns] at which the run was launched (discovery time origin)");
  app.add_option("--first-episode", options.first_episode, "first episode to run (resume)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--append", options.append, "append to trajectories.csv and episodes.csv (resume)");
  app.add_flag("--recover", options.recover,
               "restarted after a crash: continue at the first episode missing on disk");
  swarm::cli::Decorate(&app, "swarm-world",
                       swarm::cli::ExitStatusFooter({swarm::cli::kExitCannotWriteHelp}));
  if (const std::optional<int> code = swarm::cli::Parse(&app, "swarm-world", argc, argv)) {
    return *code;
  }
  try {
    const swarm::core::config::RunConfig config = swarm::runfiles::LoadRunConfig(config_path);
    return swarm::world_sim::RunWorldNode(config, options);
  } catch (const swarm::runfiles::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("swarm-world: {}", e.what());
    return swarm::runfiles::FailureExitStatus("swarm-world", e);
  }
}
