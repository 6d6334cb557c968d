#include "orchestrator/cli.hpp"

#include <CLI/CLI.hpp>

#include "orchestrator/config_loader.hpp"

namespace swarm::orchestrator {

std::variant<CliCommand, int> ParseCli(int argc, char** argv) {
  CLI::App app{"swarm: run bnl-swarm formation scenarios (world + robot agents over DDS)"};
  app.require_subcommand(1);
  CliCommand cmd;
  RunOptions& o = cmd.options;

  CLI::App* run = app.add_subcommand("run", "run a scenario and write the run folder");
  run->add_option("config", o.config, "run config (YAML)")->required();
  run->add_option("--out", o.out_dir, "run folder to create")->required();
  run->add_option("--transport", o.transport, "dds (one process per robot) or inproc")
      ->transform(
          CLI::CheckedTransformer(std::map<std::string, Transport>{{"dds", Transport::kDds},
                                                                   {"inproc", Transport::kInproc}},
                                  CLI::ignore_case));
  run->add_option("--policy", o.policy, "policy override: consensus | scripted");
  run->add_option("--episodes", o.episodes, "episode count override");
  run->add_option("--seed", o.seed, "master seed override");
  run->add_option("--progress", o.progress, "live progress line: auto | on | off")
      ->check(CLI::IsMember({"auto", "on", "off"}));

  CLI::App* validate = app.add_subcommand("validate", "check a run config and exit");
  validate->add_option("config", o.config, "run config (YAML)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  cmd.verb = validate->parsed() ? CliCommand::Verb::kValidate : CliCommand::Verb::kRun;
  return cmd;
}

void ApplyOverrides(const RunOptions& options, core::config::RunConfig* config) {
  const std::string where = "command line";
  if (options.policy) {
    const auto kind = core::config::PolicyKindFromName(*options.policy);
    if (!kind) {
      throw ConfigError(where, "--policy",
                        "unknown policy '" + *options.policy + "' (consensus, scripted)");
    }
    config->run.policy = *kind;
  }
  if (options.episodes) {
    if (*options.episodes <= 0) throw ConfigError(where, "--episodes", "must be > 0");
    config->run.episodes = *options.episodes;
  }
  if (options.seed) config->run.seed = *options.seed;
  const core::config::ConfigIssues issues = core::config::Validate(*config);
  if (!issues.empty()) {
    throw ConfigError(options.config.string(), issues.front().field, issues.front().message);
  }
}

}  // namespace swarm::orchestrator
