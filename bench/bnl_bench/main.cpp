// bnl-bench: the paper's experiments from the command line. Subcommands: bandit (paper §VII-A),
// mdp (§VII-B), control (DDPG / BDDPG, §V-C), orca (the ORCA collision-avoidance benchmark),
// rollout (replay an env episode).
// `bnl-bench` alone or with an unknown command lists the commands (cli/command_line.hpp).
// Exit status: 0 ok, 1 run failure, 2 bad input, 130 interrupted.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "bench/bnl_bench/bandit_command.hpp"
#include "bench/bnl_bench/control_command.hpp"
#include "bench/bnl_bench/mdp_command.hpp"
#include "bench/bnl_bench/orca_command.hpp"
#include "bench/bnl_bench/rollout_command.hpp"
#include "cli/command_line.hpp"

int main(int argc, char** argv) {
  CLI::App app{"bnl-bench: reproduce the BNL/IDS paper's experiments"};
  app.require_subcommand(1);
  swarm::bench::BanditOptions bandit;
  CLI::App* bandit_cmd = swarm::bench::AddBanditCommand(app, &bandit);
  swarm::bench::MdpOptions mdp;
  CLI::App* mdp_cmd = swarm::bench::AddMdpCommand(app, &mdp);
  swarm::bench::OrcaOptions orca;
  CLI::App* orca_cmd = swarm::bench::AddOrcaCommand(app, &orca);
  swarm::bench::ControlOptions control;
  CLI::App* control_cmd = swarm::bench::AddControlCommand(app, &control);
  swarm::bench::RolloutOptions rollout;
  CLI::App* rollout_cmd = swarm::bench::AddRolloutCommand(app, &rollout);
  swarm::cli::Decorate(&app, "bnl-bench", swarm::cli::ExitStatusFooter());
  if (const std::optional<int> code = swarm::cli::Parse(&app, "bnl-bench", argc, argv)) {
    return *code;
  }
  try {
    if (bandit_cmd->parsed()) return swarm::bench::RunBanditCommand(bandit);
    if (mdp_cmd->parsed()) return swarm::bench::RunMdpCommand(mdp);
    if (orca_cmd->parsed()) return swarm::bench::RunOrcaCommand(orca);
    if (control_cmd->parsed()) return swarm::bench::RunControlCommand(control);
    if (rollout_cmd->parsed()) return swarm::bench::RunRolloutCommand(rollout);
  } catch (const swarm::bench::UsageError& e) {
    std::cerr << "bnl-bench: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "bnl-bench: invalid input: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bnl-bench: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
