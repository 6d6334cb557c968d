#pragma once
/// The `swarm` command line (DESIGN.md section 5):
///   swarm run CONFIG --out DIR [--force] [--transport dds|inproc] [--policy NAME] [--episodes N]
///             [--seed N] [--progress auto|on|off] [--watch [--port P]]
///   swarm run --resume RUN_DIR [--transport dds|inproc] [--episodes N] [--progress ...]
///   swarm eval CONFIG --checkpoint FILE --out DIR [--force] [--transport dds|inproc]
///             [--episodes N] [--seed N] [--no-shield] [--progress ...] [--watch [--port P]]
///   swarm topics RUN_DIR [--secure]   (the topics of a running DDS run, orchestrator/topic_echo.hpp)
///   swarm echo RUN_DIR TOPIC [--count N] [--robot I] [--secure]   (its samples as JSON lines)
///   swarm validate CONFIG [--explain]   (--explain: the resolved config, defaults marked)
///   swarm report RUN_DIR...  [--format text|md|csv|json]   (one folder without --format: its
///             end-of-run summary; else one comparison table, orchestrator/run_comparison.hpp)
///   swarm config-reference      (prints docs/config.md, generated from the config schema)
///   swarm replay RUN_DIR [--episodes N]   (rewrites RUN_DIR/replay.html, orchestrator/replay_page.hpp)
///   swarm average RUN_DIR CKPT... --out FILE [--force]   (weight average of a run's policy
///             checkpoints, learner/checkpoint_average.hpp)
///   swarm calibrate-gate CKPT EVAL_DIR... --out FILE [--quantile Q] [--fallback F] [--force]
///             (the epistemic gate's threshold, orchestrator/gate_calibration.hpp)
///   swarm --version
///
/// `swarm` alone or with an unknown command lists the commands; an unknown command or option is
/// named with the closest known one ("did you mean", cli/command_line.hpp). Exit statuses are in
/// every --help footer: 0 ok, 1 run failure, 2 bad input, 3 DDS discovery timed out, 130
/// interrupted.
///
/// Every value is checked before anything is created or started; a bad one exits 2 with one line
/// naming the option and the problem. --out names a folder that is created if missing; an
/// existing one must hold nothing yet unless --force (overwrite the results of the run that
/// folder holds). --seed is a whole number in [0, 2^64). A run folder in use by another run
/// (its .swarm.lock held, orchestrator/run_folder_lock.hpp) is refused, even with --force.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/config/run_config.hpp"

namespace swarm::orchestrator {

enum class Transport { kDds, kInproc };

/// The port `--watch` serves the live view on without --port (orchestrator/live_view.hpp).
inline constexpr int kDefaultWatchPort = 8765;

struct RunOptions {
  std::filesystem::path config;
  std::filesystem::path out_dir;  ///< run/eval: --out; replay: RUN_DIR
  bool force{false};  ///< run/eval: --out may hold an earlier run, whose results are replaced
  Transport transport{Transport::kDds};
  std::optional<std::string> policy;  ///< overrides run.policy
  std::optional<int> episodes;        ///< overrides run.episodes; replay: episodes on the page
  std::optional<std::uint64_t> seed;  ///< overrides run.seed
  bool secure{false};                 ///< --secure: turns security.enabled on
  std::string progress{"auto"};       ///< live progress line: auto (if a terminal), on, off
  std::filesystem::path resume;       ///< run: continue this run folder from its checkpoint
  std::filesystem::path checkpoint;   ///< eval: the frozen policy
  bool no_shield{false};              ///< eval: turn the checkpoint's safety shield off
  bool no_gate{false};                ///< eval: turn the checkpoint's epistemic gate off
  bool explain{false};                ///< validate: print the resolved config, defaults marked
  std::filesystem::path run_dir;      ///< average: the run
  std::vector<std::filesystem::path> report_dirs;  ///< report: the finished run folders
  std::optional<std::string> report_format;        ///< report: --format (text, md, csv, json)
  std::vector<std::filesystem::path> parts;  ///< average: the policy checkpoints to average
  std::filesystem::path average_out;         ///< average, calibrate-gate: --out, the checkpoint to write
  bool watch{false};  ///< run/eval: serve the live view (orchestrator/live_view.hpp)
  int port{kDefaultWatchPort};  ///< run/eval: its port on 127.0.0.1 (0: a free one)
  std::string topic;                ///< echo: the topic
  std::optional<int> count;         ///< echo: stop after this many samples
  std::optional<int> robot;         ///< echo: only this robot's samples
  double gate_quantile{0.99};                ///< calibrate-gate: --quantile
  std::string gate_fallback{"lookahead"};    ///< calibrate-gate: --fallback
  bool gate_shield{false};                   ///< calibrate-gate: --shield, record the runs' shield
};

struct CliCommand {
  enum class Verb {
    kRun,
    kValidate,
    kEval,
    kConfigReference,
    kReport,
    kReplay,
    kAverage,
    kTopics,
    kEcho,
    kCalibrateGate
  };
  Verb verb{Verb::kRun};
  RunOptions options;
};

/// Parses the command line. Returns the exit code instead when nothing is to be run (--help,
/// --version: 0; usage error: 2, its message printed on stderr: one line, or for a missing or
/// unknown command that line and the list of commands).
std::variant<CliCommand, int> ParseCli(int argc, char** argv);

/// Applies the command-line overrides to a loaded config and validates the result (without the
/// DDS participant limit when options.transport is inproc). Throws
/// runfiles::ConfigError (file "command line", field "--policy" / "--episodes" / the config path) when an
/// override is invalid.
void ApplyOverrides(const RunOptions& options, core::config::RunConfig* config);

}  // namespace swarm::orchestrator
