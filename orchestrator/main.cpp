// swarm: the orchestrator CLI. `swarm validate CONFIG` checks a config; `swarm run CONFIG --out
// DIR` resolves it, writes the run folder and runs it in process or over DDS (one process per
// robot). Exit codes: 0 ok, 1 runtime failure, 2 bad config or usage, 3 discovery timeout,
// 130 interrupted.
#include <unistd.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <variant>

#include "orchestrator/cli.hpp"
#include "orchestrator/config_loader.hpp"
#include "orchestrator/inproc_runner.hpp"
#include "orchestrator/report.hpp"
#include "orchestrator/run_node.hpp"
#include "orchestrator/supervisor.hpp"

namespace {

namespace fs = std::filesystem;
namespace orch = swarm::orchestrator;

fs::path ExeDir() { return fs::read_symlink("/proc/self/exe").parent_path(); }

orch::RunReport RunInprocess(const swarm::core::config::RunConfig& config,
                             const orch::RunOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const orch::InprocResult result = orch::RunInproc(config, options.out_dir);
  orch::RunReport r;
  r.metrics = result.metrics;
  r.ticks_per_second = result.wall_seconds > 0.0
                           ? static_cast<double>(result.metrics.ticks) / result.wall_seconds
                           : 0.0;
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  r.transport = "inproc";
  return r;
}

int Run(const orch::RunOptions& options, const orch::SignalWatch& signals) {
  swarm::core::config::RunConfig config = orch::LoadRunConfig(options.config);
  orch::ApplyOverrides(options, &config);
  // Nothing has started yet; from here on the run folder exists.
  fs::create_directories(options.out_dir / "logs");
  fs::create_directories(options.out_dir / "plots");
  std::ofstream(options.out_dir / "config.yaml") << orch::DumpRunConfig(config);

  orch::RunReport report;
  if (options.transport == orch::Transport::kInproc) {
    report = RunInprocess(config, options);
  } else {
    const orch::DdsRunOutcome outcome = orch::RunOverDds(config, options, ExeDir(), signals);
    if (outcome.exit_code != 0) return outcome.exit_code;
    report = outcome.report;
  }
  orch::WriteMetricsJson(report, options.out_dir / "metrics.json");
  orch::PlotTrajectories(ExeDir(), options.out_dir);
  std::cout << "swarm: " << report.metrics.episodes << " episodes, " << report.metrics.ticks
            << " ticks at " << static_cast<long>(report.ticks_per_second) << " ticks/s ("
            << report.transport << ", " << report.processes << " processes, " << report.restarts
            << " restarts), success " << report.metrics.success_rate << ", formation error "
            << report.metrics.mean_formation_error_m << " m -> " << options.out_dir.string()
            << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Before any thread exists (DDS starts threads), so SIGINT/SIGTERM are blocked in all of them.
  const orch::SignalWatch signals;
  const std::variant<orch::CliCommand, int> parsed = orch::ParseCli(argc, argv);
  if (const int* code = std::get_if<int>(&parsed)) return *code;
  const orch::CliCommand& cmd = std::get<orch::CliCommand>(parsed);
  try {
    if (cmd.verb == orch::CliCommand::Verb::kValidate) {
      orch::LoadRunConfig(cmd.options.config);
      std::cout << cmd.options.config.string() << ": ok\n";
      return 0;
    }
    return Run(cmd.options, signals);
  } catch (const orch::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "swarm: " << e.what() << "\n";
    return 1;
  }
}
