// swarm: the orchestrator CLI. `swarm validate CONFIG` checks a config; `swarm config-reference`
// prints the config reference (docs/config.md) generated from the schema; `swarm run CONFIG --out
// DIR` resolves it, writes the run folder and runs it in process or over DDS (one process per
// robot, plus the learner for a learned policy); `swarm run --resume RUN_DIR` continues a
// learning run from its checkpoint; `swarm eval CONFIG --checkpoint FILE --out DIR` evaluates a
// frozen policy; both end with the summary table of orchestrator/run_summary.hpp, which
// `swarm report RUN_DIR` prints for a finished run folder (`swarm report A B ...`: one
// comparison table of several, orchestrator/run_comparison.hpp). `swarm replay RUN_DIR` rewrites a
// run folder's replay.html. `swarm average RUN_DIR CKPT... --out FILE` writes the weight average of
// a run's policy checkpoints. `swarm validate CONFIG --explain` prints the resolved config with its
// defaults marked. `--watch` serves a run's live view on 127.0.0.1 (orchestrator/live_view.hpp);
// `swarm topics RUN_DIR` and `swarm echo RUN_DIR TOPIC` observe a running DDS run read-only
// (orchestrator/topic_echo_node.hpp). A run holds the lock of its folder (orchestrator/run_folder_lock.hpp) from
// before it reads or writes anything there until it exits. Exit codes: 0 ok, 1 runtime failure,
// 2 bad config, checkpoint, usage or run folder (in use, or not empty without --force; not a
// finished run for report or replay), 3 discovery timeout, 130 interrupted.
#include <unistd.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "cli/data_path.hpp"
#include "core/config/config_reference.hpp"
#include "core/formation/learning_setup.hpp"
#include "idl/files/config_loader.hpp"
#include "idl/files/file_write.hpp"
#include "learner/checkpoint.hpp"
#include "learner/checkpoint_average.hpp"
#include "orchestrator/gate_calibration.hpp"
#include "learner/save_checkpoints.hpp"
#include "orchestrator/cli.hpp"
#include "orchestrator/config_explain.hpp"
#include "orchestrator/inproc_runner.hpp"
#include "orchestrator/live_view.hpp"
#include "orchestrator/observer_file.hpp"
#include "orchestrator/progress.hpp"
#include "orchestrator/exploration_report.hpp"
#include "orchestrator/replay_page.hpp"
#include "orchestrator/run_comparison.hpp"
#include "orchestrator/report.hpp"
#include "orchestrator/run_folder_lock.hpp"
#include "orchestrator/run_job.hpp"
#include "orchestrator/run_node.hpp"
#include "orchestrator/run_summary.hpp"
#include "orchestrator/supervisor.hpp"
#include "orchestrator/topic_echo_node.hpp"
#include "world_sim/result_files.hpp"
#include "world_sim/run_recorder.hpp"

namespace {

namespace fs = std::filesystem;
namespace orch = swarm::orchestrator;
namespace rf = swarm::runfiles;


orch::RunReport RunInprocess(const orch::RunJob& job, const orch::SignalWatch& signals,
                             orch::LiveView* live) {
  const auto started = std::chrono::steady_clock::now();
  orch::InprocOptions options;
  std::optional<orch::ObserverFile> observe;
  if (live) {
    options.on_snapshot = [live](const swarm::core::formation::WorldSnapshot& s) {
      live->Feed().Offer(s);
    };
    observe.emplace(job.out_dir, orch::ObserverInfo{getpid(), "inproc", live->Url(), {}});
  }
  options.frozen_models = job.frozen_models;
  options.first_episode = job.first_episode;
  options.append = job.resume;
  if (job.resume_checkpoint) options.resume = &*job.resume_checkpoint;
  std::int64_t last_checkpoint =
      job.resume_checkpoint ? job.resume_checkpoint->progress.stats.episodes_processed : 0;
  std::uint64_t checkpoints = 0;
  if (swarm::core::config::IsLearned(job.config.run.policy) && !job.eval) {
    const auto checkpoint = [&](const swarm::learner::Learner& learner) {
      swarm::learner::SaveRunCheckpoints(job.out_dir, job.config, learner);
      last_checkpoint = learner.Stats().episodes_processed;
      ++checkpoints;
    };
    // `checkpoint` is copied in: it ends with this block, the callbacks run later.
    options.after_episode = [&, checkpoint](const swarm::learner::Learner& learner) {
      const std::int64_t done = learner.Stats().episodes_processed;
      if (done - last_checkpoint >= job.config.learning.checkpoint_every_episodes) {
        checkpoint(learner);
      }
    };
    // The last finished episode's checkpoint, also when a signal ended the run early: a
    // `--resume` continues from there (nothing to write when no episode finished since the last).
    options.at_end = [&, checkpoint](const swarm::learner::Learner& learner) {
      if (learner.Stats().episodes_processed != last_checkpoint) checkpoint(learner);
    };
  }
  orch::ProgressLine progress(job.progress, job.config.run.episodes);
  std::int64_t ticks = 0;
  int collision_episodes = 0;
  int episode = job.first_episode;
  options.on_episode = [&](const swarm::core::formation::EpisodeResult& e) {
    ticks += e.ticks;
    if (e.collisions > 0) ++collision_episodes;
    progress.Update(episode++, ticks, collision_episodes);
  };
  // SIGINT/SIGTERM end the run between two ticks (the signalfd is read every 256 ticks).
  std::uint64_t polls = 0;
  int signal_received = 0;
  options.should_stop = [&] {
    if (signal_received == 0 && ++polls % 256 == 0) signal_received = signals.Pending();
    return signal_received != 0;
  };
  const orch::InprocResult result = orch::RunInproc(job.config, job.out_dir, options);
  if (live) live->MarkEnded();
  progress.Finish();
  orch::RunReport r;
  r.metrics = result.metrics;
  r.ticks_per_second = result.wall_seconds > 0.0
                           ? static_cast<double>(result.metrics.ticks) / result.wall_seconds
                           : 0.0;
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  r.transport = "inproc";
  r.interrupted = result.interrupted;
  if (result.interrupted) std::cerr << "swarm: signal " << signal_received << ", run stopped\n";
  if (result.learner) {
    swarm::learner::LearnerReport learner;
    learner.stats = *result.learner;
    learner.checkpoints = checkpoints;
    learner.final_version = result.final_version;
    learner.models = swarm::core::formation::NumModels(job.config.learning, job.config.scenario);
    learner.resumed = job.resume;
    learner.resumed_at_episode = job.resume ? job.first_episode : -1;
    r.learner = learner;
  }
  return r;
}

// The run folder's replay.html (orchestrator/replay_page.hpp). A run's results stand without it:
// a failure is reported, not fatal.
void WriteReplay(const fs::path& run_dir, int episodes) {
  try {
    orch::WriteReplayPage(run_dir, episodes);
  } catch (const std::exception& e) {
    std::cerr << "swarm: replay.html not written: " << e.what() << "\n";
  }
}

// The run folder's exploration.csv and plots/exploration.png for a learned policy, one row per
// checkpoint interval (orchestrator/exploration_report.hpp); reported, not fatal, like the replay.
void WriteExploration(const fs::path& run_dir, int interval_episodes) {
  try {
    orch::WriteExplorationReport(swarm::cli::ExecutableDir(), run_dir, interval_episodes);
  } catch (const std::exception& e) {
    std::cerr << "swarm: exploration.csv not written: " << e.what() << "\n";
  }
}

// The report step of every run, finished, interrupted or failed: metrics.json and the summary
// over the episodes on disk; the plots and replay.html unless the run failed (a failure is a
// disk that may be full: the small metrics.json goes first). Returns the exit status.
int FinishRun(const orch::RunJob& job, const std::string& config_yaml, orch::RunReport report,
              int exit_code) {
  // The metrics cover every episode on disk (a resumed run's earlier ones too).
  // (None when a signal came before the first episode started.)
  const fs::path episodes = job.out_dir / "episodes.csv";
  report.metrics = swarm::core::formation::Aggregate(
      fs::exists(episodes) ? swarm::world_sim::ReadEpisodesCsv(episodes)
                           : std::vector<swarm::core::formation::EpisodeResult>{});
  report.policy = swarm::core::config::PolicyKindName(job.config.run.policy);
  report.provenance = orch::MakeProvenance(job.config, report.transport, config_yaml);
  bool metrics_written = true;
  try {
    orch::WriteMetricsJson(report, job.out_dir / "metrics.json");
  } catch (const rf::WriteError& e) {
    std::cerr << "swarm: metrics.json not written: " << e.what() << "\n";
    metrics_written = false;
    if (exit_code == 0) exit_code = 1;
  }
  std::cout << orch::FormatRunSummary(orch::MetricsJson(report));
  if (exit_code != 0) {
    std::cout << "swarm: the run failed"
              << (metrics_written ? "; metrics.json covers the finished episodes" : "")
              << " -> " << job.out_dir.string() << "\n";
    return exit_code;
  }
  orch::PlotTrajectories(swarm::cli::ExecutableDir(), job.out_dir);
  if (swarm::core::config::IsLearned(job.config.run.policy) && !job.eval &&
      !orch::PlotTrainingCurves(swarm::cli::ExecutableDir(), job.out_dir)) {
    std::cout << "swarm: plots/training_curves.png not drawn (logs/plot.log says why: "
                 "/usr/bin/python3 with matplotlib is needed); its data is episodes.csv\n";
  }
  WriteReplay(job.out_dir, orch::kDefaultReplayEpisodes);
  WriteExploration(job.out_dir, job.config.learning.checkpoint_every_episodes);
  if (report.interrupted) {
    std::cout << "swarm: interrupted; metrics.json, replay.html and the plots cover the finished "
                 "episodes -> "
              << job.out_dir.string() << "\n";
    return 130;
  }
  std::cout << "swarm: " << report.metrics.ticks << " ticks in " << report.processes
            << (report.processes == 1 ? " process" : " processes") << " -> "
            << job.out_dir.string() << "\n";
  return 0;
}

// `view`: the --watch live view, or null.
int Run(const orch::RunJob& job, orch::RunFolderLock* lock, const orch::SignalWatch& signals,
        orch::LiveView* view) {
  // Nothing has started yet; from here on the run folder exists, and the lock comes before
  // anything else is written into it.
  fs::create_directories(job.out_dir);
  lock->Take(job.out_dir, /*create=*/true);
  if (job.force) orch::RemoveRunOutputs(job.out_dir);
  if (job.experiment) orch::WriteExperimentRecord(job.out_dir, *job.experiment);
  for (const std::string& note : job.notes) {
    std::cout << "swarm " << (job.eval ? "eval" : "run") << ": " << note << "\n";
  }
  fs::create_directories(job.out_dir / "logs");
  fs::create_directories(job.out_dir / "plots");
  const std::string config_yaml = rf::DumpRunConfig(job.config);
  rf::WriteFileAtomically(job.out_dir / "config.yaml", config_yaml);
  // A resumed run drops the rows of episodes played after its checkpoint: they are played again.
  if (job.resume) swarm::world_sim::TruncateResults(job.out_dir, job.first_episode);

  // A run that fails (a process that cannot write its results, one down for good) still gets
  // the report of its finished episodes, marked with the failure, and its exit status.
  orch::RunReport report;
  int exit_code = 0;
  if (job.transport == orch::Transport::kInproc) {
    try {
      report = RunInprocess(job, signals, view);
    } catch (const rf::WriteError& e) {
      std::cerr << "swarm: " << e.what() << "\n";
      report.transport = "inproc";
      report.failure = e.what();
      exit_code = 1;
    }
  } else {
    const orch::DdsRunOutcome outcome =
        orch::RunOverDds(job, swarm::cli::ExecutableDir(), signals, view);
    report = outcome.report;
    if (outcome.exit_code != 0 && !outcome.report.interrupted) {
      report.transport = "dds";
      report.failure = outcome.failure;
      exit_code = outcome.exit_code;
    }
  }
  return FinishRun(job, config_yaml, report, exit_code);
}

// swarm average (learner/checkpoint_average.hpp). The run folder is read under its lock, so not
// while a run writes it.
int Average(const orch::RunOptions& o) {
  if (fs::exists(o.average_out) && !o.force) {
    std::cerr << "swarm average: " << o.average_out.string()
              << " exists (--force replaces it)\n";
    return 2;
  }
  const fs::path folder = fs::absolute(o.average_out).parent_path();
  if (!fs::is_directory(folder)) {
    std::cerr << "swarm average: --out: no folder " << folder.string() << "\n";
    return 2;
  }
  orch::RunFolderLock lock;
  lock.Take(o.run_dir, /*create=*/false);
  const swarm::core::config::RunConfig config = rf::LoadRunConfig(o.run_dir / "config.yaml");
  const swarm::learner::TrainingCheckpoint run =
      swarm::learner::ReadTrainingCheckpoint(swarm::learner::TrainingCheckpointPath(o.run_dir));
  std::vector<swarm::learner::PolicyCheckpoint> parts;
  for (const fs::path& p : o.parts) parts.push_back(swarm::learner::ReadPolicyCheckpoint(p));
  const swarm::learner::PolicyCheckpoint mean =
      swarm::learner::AverageCheckpoints(config, run, parts, o.parts);
  swarm::learner::WritePolicyCheckpoint(o.average_out, mean);
  std::cout << "swarm: " << o.average_out.string() << ": the mean of " << parts.size()
            << (parts.size() == 1 ? " checkpoint of " : " checkpoints of ") << o.run_dir.string()
            << " (episodes";
  for (const swarm::learner::PolicyCheckpoint& p : parts) std::cout << " " << p.header.episodes;
  std::cout << "), version " << mean.models.front().version << ", posteriors refit on the run's "
            << "replay after episode " << run.header.episodes << "\n";
  return 0;
}

// swarm report: one folder's end-of-run summary, or the comparison table of several.
int Report(const orch::RunOptions& o) {
  if (o.report_dirs.size() == 1 && !o.report_format) {
    std::cout << orch::FormatRunSummary(orch::ReadFinishedRunMetrics(o.report_dirs.front()));
    return 0;
  }
  const std::optional<orch::TableFormat> format =
      orch::TableFormatFromName(o.report_format.value_or("text"));
  std::cout << orch::FormatRunComparison(orch::ReadComparedRuns(o.report_dirs), *format);
  return 0;
}

// swarm calibrate-gate (orchestrator/gate_calibration.hpp).
int CalibrateGate(const orch::RunOptions& o) {
  if (fs::exists(o.average_out) && !o.force) {
    std::cerr << "swarm calibrate-gate: " << o.average_out.string()
              << " exists (--force replaces it)\n";
    return 2;
  }
  const swarm::learner::PolicyCheckpoint in = swarm::learner::ReadPolicyCheckpoint(o.checkpoint);
  std::size_t decisions = 0;
  swarm::learner::PolicyCheckpoint gated;
  try {
    gated = orch::CalibrateGate(in, o.parts, o.gate_quantile,
                                *swarm::core::config::EpistemicFallbackFromName(o.gate_fallback),
                                &decisions);
    if (o.gate_shield) gated = orch::WithShield(gated, orch::ShieldOfRuns(o.parts));
  } catch (const std::invalid_argument& e) {
    std::cerr << "swarm " << e.what() << "\n";
    return 2;
  }
  swarm::learner::WritePolicyCheckpoint(o.average_out, gated);
  std::cout << "swarm: " << o.average_out.string() << ": epistemic gate at zeta "
            << gated.header.epistemic_gate->zeta_threshold << " (the " << o.gate_quantile
            << " quantile of " << decisions << " decisions), handing over to " << o.gate_fallback;
  if (o.gate_shield) {
    std::cout << "; " << swarm::learner::DescribeShield(gated.header.safety_shield);
  }
  std::cout << "\n";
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
    if (cmd.verb == orch::CliCommand::Verb::kConfigReference) {
      std::cout << swarm::core::config::ConfigReferenceMarkdown();
      return 0;
    }
    if (cmd.verb == orch::CliCommand::Verb::kReplay) {
      orch::RunFolderLock lock;  // not while a run writes the folder
      lock.Take(cmd.options.out_dir, /*create=*/false);
      const orch::ReplayPageSummary page = orch::WriteReplayPage(
          cmd.options.out_dir, cmd.options.episodes.value_or(orch::kDefaultReplayEpisodes));
      std::cout << "swarm: " << page.path.string() << " (showing " << page.shown << " of "
                << page.total << " episodes)\n";
      return 0;
    }
    if (cmd.verb == orch::CliCommand::Verb::kValidate) {
      const swarm::core::config::RunConfig config = rf::LoadRunConfig(cmd.options.config);
      if (cmd.options.explain) {
        std::ifstream in(cmd.options.config);
        const std::string text{std::istreambuf_iterator<char>(in),
                               std::istreambuf_iterator<char>()};
        std::cout << orch::ExplainConfig(config, text);
      }
      std::cout << cmd.options.config.string() << ": ok\n";
      return 0;
    }
    if (cmd.verb == orch::CliCommand::Verb::kAverage) return Average(cmd.options);
    if (cmd.verb == orch::CliCommand::Verb::kTopics || cmd.verb == orch::CliCommand::Verb::kEcho) {
      try {
        return cmd.verb == orch::CliCommand::Verb::kTopics
                   ? orch::ListTopics(cmd.options.run_dir, cmd.options.secure, std::cout)
                   : orch::EchoTopic(cmd.options.run_dir, cmd.options.topic,
                                     {cmd.options.count, cmd.options.robot, cmd.options.secure},
                                     signals, std::cout);
      } catch (const std::invalid_argument& e) {  // an option that does not fit the run
        std::cerr << "swarm: " << e.what() << "\n";
        return 2;
      }
    }
    if (cmd.verb == orch::CliCommand::Verb::kCalibrateGate) return CalibrateGate(cmd.options);
    if (cmd.verb == orch::CliCommand::Verb::kReport) return Report(cmd.options);
    // A folder in use is refused before anything in it is read (a lock file exists) or written.
    orch::RunFolderLock lock;
    lock.Take(orch::TargetFolder(cmd.options), /*create=*/false);
    const orch::RunJob job = orch::PrepareJob(cmd);
    // --watch: bound before anything is created (a port in use is bad input) and before a DDS
    // run moves into its own network namespace, so that it serves the host's loopback
    // (orchestrator/live_view.hpp).
    std::optional<orch::LiveView> live;
    if (job.watch_port) {
      try {
        live.emplace(job.config, job.out_dir,
                     job.transport == orch::Transport::kInproc ? "inproc" : "dds",
                     *job.watch_port);
      } catch (const std::runtime_error& e) {
        std::cerr << "swarm: --port: " << e.what() << "\n";
        return 2;
      }
      std::cerr << "swarm: live view at " << live->Url() << "\n";
    }
    return Run(job, &lock, signals, live ? &*live : nullptr);
  } catch (const orch::ReplayInputError& e) {
    std::cerr << "swarm replay: " << e.what() << "\n";
    return 2;
  } catch (const orch::ObserverFileError& e) {
    std::cerr << "swarm: " << e.what() << "\n";
    return 2;
  } catch (const orch::NotAFinishedRun& e) {
    std::cerr << "swarm report: " << e.what() << "\n";
    return 2;
  } catch (const orch::RunFolderBusy& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const rf::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const swarm::learner::CheckpointError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "swarm: " << e.what() << "\n";
    return 1;
  }
}
