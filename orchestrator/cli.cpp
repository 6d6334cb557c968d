#include "orchestrator/cli.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <iostream>
#include <vector>
#include <cstdint>
#include <limits>
#include <string>

#include "cli/command_line.hpp"
#include "cli/data_path.hpp"
#include "idl/files/config_loader.hpp"
#include "orchestrator/replay_page.hpp"
#include "orchestrator/run_comparison.hpp"

namespace swarm::orchestrator {

namespace {

// --out names a folder: an empty value would mean the current one.
CLI::Validator NamesAFolder() {
  return CLI::Validator(
      [](const std::string& value) {
        return value.empty() ? std::string("must name a folder, not be empty") : std::string();
      },
      "DIR");
}

// --seed: decimal digits only, within std::uint64_t. CLI11 would wrap "-1" to 2^64 - 1 and read
// "010" as octal, so the value is checked here and handed on in canonical decimal.
CLI::Validator WholeNumber64() {
  return CLI::Validator(
      [](std::string& value) {
        std::uint64_t n = 0;
        const char* end = value.data() + value.size();
        const std::from_chars_result r = std::from_chars(value.data(), end, n);
        if (value.empty() || r.ec != std::errc() || r.ptr != end) {
          return "must be a whole number from 0 to " +
                 std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", not '" + value +
                 "'";
        }
        value = std::to_string(n);
        return std::string();
      },
      "UINT64");
}

// CONFIG and --checkpoint: a relative path missing from the current folder is the project's own
// file of that name, in the install prefix or the build's source tree (cli/data_path.hpp).
CLI::Validator ProjectDataPath() {
  return CLI::Validator(
      [](std::string& value) {
        value = cli::ResolveDataPath(value).string();
        return std::string();
      },
      "PATH");
}

std::string ConfigHelp() { return std::string("run config (YAML; ") + cli::kDataPathRule + ")"; }

constexpr const char* kForceHelp =
    "overwrite the results in the --out folder: an earlier run's config.yaml, metrics.json, "
    "CSV files, logs/, plots/ and checkpoints/ are removed first (other files stay); a folder "
    "in use by another run is still refused";

// The policy names of core/config/run_config.hpp, one per entry.
std::vector<std::string> PolicyNames() {
  std::vector<std::string> names;
  const std::string all(core::config::PolicyKindNames());
  for (std::size_t at = 0; at < all.size();) {
    const std::size_t comma = all.find(',', at);
    const std::size_t stop = comma == std::string::npos ? all.size() : comma;
    names.push_back(all.substr(at, stop - at));
    at = stop == all.size() ? stop : all.find_first_not_of(' ', stop + 1);
  }
  return names;
}

void AddRunOptions(CLI::App* cmd, RunOptions* o) {
  cli::Choice(cmd->add_option_function<std::string>(
                  "--transport",
                  [o](const std::string& v) {
                    o->transport = v == "inproc" ? Transport::kInproc : Transport::kDds;
                  },
                  "dds: one process per robot over loopback DDS; inproc: one process"),
              {"dds", "inproc"}, "dds");
  cmd->add_option("--episodes", o->episodes,
                  "episodes to play (default: the config's run.episodes)");
  cli::Choice(cmd->add_option("--progress", o->progress,
                              "live progress line on stderr (auto: when it is a terminal)"),
              {"auto", "on", "off"}, "auto");
  cmd->add_flag("--secure", o->secure,
                "DDS Security: a per-run CA, one identity per process, signed permissions, "
                "encrypted traffic (as security.enabled: true; --transport dds only)");
  CLI::Option* watch = cmd->add_flag("--watch", o->watch,
                "serve the run's live view at http://127.0.0.1:PORT/ while it runs (robots, "
                "graph, episode and tick, rates so far, training curve); loopback only");
  cmd->add_option("--port", o->port,
                  "the live view's port (default " + std::to_string(kDefaultWatchPort) +
                      "; 0: a free one, named on stderr and in RUN_DIR/observe.json)")
      ->check(CLI::Range(0, 65535))
      ->needs(watch);
}

// swarm topics / swarm echo (orchestrator/topic_echo.hpp).
void AddObserverCommands(CLI::App* app, RunOptions* o, CLI::App** topics, CLI::App** echo) {
  *topics = app->add_subcommand(
      "topics", "list the DDS topics of a running run (joins its namespace and domain "
                "read-only, as ros2 topic list)");
  (*topics)->add_option("run_dir", o->run_dir, "the folder of a running `swarm run` (dds)")
      ->required();
  *echo = app->add_subcommand(
      "echo", "print a running run's samples of TOPIC as JSON lines (read-only, as ros2 topic "
              "echo); Ctrl-C stops");
  (*echo)->add_option("run_dir", o->run_dir, "the folder of a running `swarm run` (dds)")
      ->required();
  (*echo)->add_option("topic", o->topic, "a topic of `swarm topics`, e.g. swarm/world_state")
      ->required();
  (*echo)->add_option("--count", o->count, "stop after N samples")->check(CLI::PositiveNumber);
  (*echo)->add_option("--robot", o->robot,
                      "only robot I's samples (agent_state, command: its partition; "
                      "world_state: its body and outcome)")
      ->check(CLI::NonNegativeNumber);
  for (CLI::App* c : {*topics, *echo}) {
    c->add_flag("--secure", o->secure,
                "for a --secure run: use the read-only observer identity the run issued "
                "(RUN_DIR/security/observer); without it a secure run's traffic cannot be read");
  }
}

}  // namespace

std::variant<CliCommand, int> ParseCli(int argc, char** argv) {
  CLI::App app{"swarm: run bnl-swarm formation scenarios (world + robot agents over DDS)"};
  app.require_subcommand(1);
  CliCommand cmd;
  RunOptions& o = cmd.options;

  CLI::App* run = app.add_subcommand("run", "run a scenario and write the run folder");
  CLI::Option* config =
      run->add_option("config", o.config, ConfigHelp())->transform(ProjectDataPath());
  CLI::Option* out =
      run->add_option("--out", o.out_dir, "run folder to write (created if missing)")
          ->check(NamesAFolder());
  CLI::Option* force = run->add_flag("--force", o.force, kForceHelp);
  CLI::Option* resume = run->add_option(
      "--resume", o.resume, "continue a learning run folder from its last checkpoint");
  config->excludes(resume);
  out->excludes(resume);
  force->excludes(resume);
  cli::Choice(run->add_option("--policy", o.policy, "policy the robots run"), PolicyNames(),
              "the config's run.policy");
  run->add_option("--seed", o.seed, "master seed (default: the config's run.seed)")
      ->transform(WholeNumber64());
  AddRunOptions(run, &o);

  CLI::App* eval = app.add_subcommand("eval", "evaluate a frozen learned policy");
  eval->add_option("config", o.config, ConfigHelp())->required()->transform(ProjectDataPath());
  eval->add_option("--checkpoint", o.checkpoint,
                   "policy or training checkpoint (its policy replaces run.policy), or a run "
                   "folder: its checkpoints/policy.ckpt (" +
                       std::string(cli::kDataPathRule) + ", e.g. models/bnl_ids_formation.ckpt)")
      ->required()
      ->transform(ProjectDataPath());
  eval->add_option("--out", o.out_dir, "run folder to write (created if missing)")
      ->required()
      ->check(NamesAFolder());
  eval->add_flag("--force", o.force, kForceHelp);
  eval->add_flag("--no-shield", o.no_shield,
                 "evaluate without the safety shield the checkpoint was trained with (to measure "
                 "what the shield does)");
  eval->add_flag("--no-gate", o.no_gate,
                 "evaluate without the epistemic gate calibrated into the checkpoint (to measure "
                 "what the gate does)");
  eval->add_option("--seed", o.seed,
                   "master seed (default: the config's run.seed, or the next one up when the "
                   "checkpoint was trained with it; the run says which)")
      ->transform(WholeNumber64());
  AddRunOptions(eval, &o);

  CLI::App* validate = app.add_subcommand("validate", "check a run config and exit");
  validate->add_option("config", o.config, ConfigHelp())
      ->required()
      ->transform(ProjectDataPath());
  validate->add_flag("--explain", o.explain,
                     "print the resolved config (every field; '# default' marks those the file "
                     "leaves out) and a one-line summary");

  CLI::App* report = app.add_subcommand(
      "report",
      "compare finished run folders in one table (one folder without --format: its end-of-run "
      "summary)");
  report->add_option("run_dirs", o.report_dirs, "run folders written by swarm run or swarm eval")
      ->required();
  cli::Choice(report->add_option("--format", o.report_format,
                                 "the comparison table as aligned text, a Markdown table, CSV "
                                 "(rates as fractions, SI units) or a JSON array"),
              {std::begin(kTableFormatNames), std::end(kTableFormatNames)}, "text");

  CLI::App* reference = app.add_subcommand(
      "config-reference", "print the run config reference (docs/config.md) from the schema");

  CLI::App* replay = app.add_subcommand(
      "replay", "(re)write RUN_DIR/replay.html, the run's animated replay page");
  replay->add_option("run_dir", o.out_dir, "a finished run folder")->required();
  replay
      ->add_option("--episodes", o.episodes,
                   "episodes on the page, the first N finished ones (default " +
                       std::to_string(kDefaultReplayEpisodes) + ")")
      ->check(CLI::PositiveNumber);

  CLI::App* average = app.add_subcommand(
      "average", "average a training run's policy checkpoints weight by weight into one");
  average->add_option("run_dir", o.run_dir,
                      "the training run folder (its config.yaml and checkpoints/learner.ckpt)")
      ->required();
  average->add_option("checkpoints", o.parts, "policy checkpoints the run wrote (copies of its "
                                              "checkpoints/policy.ckpt at chosen episodes)")
      ->required();
  average->add_option("--out", o.average_out, "the policy checkpoint to write")->required();
  average->add_flag("--force", o.force, "replace --out if it exists");

  CLI::App* topics = nullptr;
  CLI::App* echo = nullptr;
  AddObserverCommands(&app, &o, &topics, &echo);
  CLI::App* calibrate = app.add_subcommand(
      "calibrate-gate",
      "write CKPT with its epistemic gate at the zeta quantile of evaluations on its training "
      "distribution");
  calibrate->add_option("checkpoint", o.checkpoint, "the policy checkpoint to calibrate")
      ->required();
  calibrate
      ->add_option("runs", o.parts,
                   "swarm eval folders of CKPT without a gate (--no-gate) on training scenes")
      ->required();
  calibrate->add_option("--out", o.average_out, "the gated policy checkpoint to write")
      ->required();
  calibrate->add_option("--quantile", o.gate_quantile, "zeta quantile of the threshold")
      ->check(CLI::Range(0.0, 1.0));
  calibrate
      ->add_option("--fallback", o.gate_fallback,
                   "whom a robot hands over to: orca, the shield's most conservative action "
                   "(conservative), or the lookahead planner (lookahead)")
      ->check(CLI::IsMember({"orca", "conservative", "lookahead"}));
  calibrate->add_flag("--shield", o.gate_shield,
                      "also record the safety shield the runs played with, for a network trained "
                      "without one: swarm eval then runs --out with it (--no-shield turns it off)");
  calibrate->add_flag("--force", o.force, "replace --out if it exists");

  cli::Decorate(&app, "swarm", cli::ExitStatusFooter({"3    DDS discovery timed out"}));
  if (const std::optional<int> code = cli::Parse(&app, "swarm", argc, argv)) return *code;
  if (run->parsed() && o.resume.empty() && (o.config.empty() || out->count() == 0)) {
    std::cerr << "swarm: run needs CONFIG and --out DIR, or --resume RUN_DIR "
                 "(see swarm run --help)\n";
    return cli::kExitBadInput;
  }
  cmd.verb = validate->parsed()    ? CliCommand::Verb::kValidate
             : reference->parsed() ? CliCommand::Verb::kConfigReference
             : report->parsed()    ? CliCommand::Verb::kReport
             : eval->parsed()      ? CliCommand::Verb::kEval
             : replay->parsed()    ? CliCommand::Verb::kReplay
             : average->parsed()   ? CliCommand::Verb::kAverage
             : topics->parsed()    ? CliCommand::Verb::kTopics
             : echo->parsed()      ? CliCommand::Verb::kEcho
             : calibrate->parsed() ? CliCommand::Verb::kCalibrateGate
                                   : CliCommand::Verb::kRun;
  return cmd;
}

void ApplyOverrides(const RunOptions& options, core::config::RunConfig* config) {
  const std::string where = "command line";
  if (options.policy) {
    const auto kind = core::config::PolicyKindFromName(*options.policy);
    if (!kind) {
      throw runfiles::ConfigError(where, "--policy",
                        "unknown policy '" + *options.policy + "' (" +
                            std::string(core::config::PolicyKindNames()) + ")");
    }
    config->run.policy = *kind;
  }
  if (options.episodes) {
    if (*options.episodes <= 0) throw runfiles::ConfigError(where, "--episodes", "must be > 0");
    config->run.episodes = *options.episodes;
  }
  if (options.seed) config->run.seed = *options.seed;
  if (options.secure) config->security.enabled = true;
  // An in-process run has no DDS participants, so no participant limit.
  const core::config::ConfigIssues issues =
      options.transport == Transport::kInproc
          ? core::config::ValidateWithoutParticipantLimit(*config)
          : core::config::Validate(*config);
  if (!issues.empty()) {
    throw runfiles::ConfigError(options.config.string(), issues.front().field, issues.front().message);
  }
}

}  // namespace swarm::orchestrator
