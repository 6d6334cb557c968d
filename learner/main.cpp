// swarm-learner: the central learner of a DDS run with a learned policy. Normally started (and
// restarted with --resume after a crash) by `swarm run`, which passes the resolved config, the
// claimed domain id and the run id, and sets CYCLONEDDS_URI; `swarm eval` starts it with
// --serve CHECKPOINT.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <optional>
#include <exception>
#include <iostream>

#include "cli/command_line.hpp"
#include "idl/files/config_loader.hpp"
#include "idl/files/process_failure.hpp"
#include "learner/learner_node.hpp"

int main(int argc, char** argv) {
  CLI::App app{"swarm-learner: the central learner of a bnl-swarm run over DDS"};
  std::string config_path;
  swarm::learner::LearnerNodeOptions options;
  app.add_option("--config", config_path, "resolved run config (YAML)")->required();
  app.add_option("--out", options.out_dir, "run folder (exists)")->required();
  app.add_option("--domain", options.domain_id, "DDS domain id")
      ->required()
      ->check(CLI::Range(0, 230));
  app.add_option("--run-id", options.run_id, "run id stamped into every sample")->required();
  app.add_option("--identities", options.identities,
                 "folder of the writer identities to trust (idl/provenance.hpp)")
      ->required();
  app.add_flag("--resume", options.resume,
               "continue from <out>/checkpoints/learner.ckpt when it exists");
  app.add_option("--serve", options.serve,
                 "publish the models of this policy checkpoint and learn nothing (swarm eval)");
  swarm::cli::Decorate(&app, "swarm-learner",
                       swarm::cli::ExitStatusFooter({swarm::cli::kExitCannotWriteHelp}));
  if (const std::optional<int> code = swarm::cli::Parse(&app, "swarm-learner", argc, argv)) {
    return *code;
  }
  try {
    const swarm::core::config::RunConfig config = swarm::runfiles::LoadRunConfig(config_path);
    return swarm::learner::RunLearnerNode(config, options);
  } catch (const swarm::runfiles::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("swarm-learner: {}", e.what());
    return swarm::runfiles::FailureExitStatus("swarm-learner", e);
  }
}
