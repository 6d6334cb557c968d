#pragma once
/// Process supervision for `swarm run --transport dds`: fork/exec of the world and agent
/// processes, per-process log files, restart of crashed processes, and shutdown.
///
/// Restart policy, for a process with restart_on_crash:
///   - It is restarted when it dies by a signal or exits non-zero, except exit 2 (bad config or
///     checkpoint) and exit 3 (discovery timeout): those are final answers, not crashes, and a
///     new attempt would give the same one.
///   - Exit 5 (cli::kExitCannotWrite: it could not write its results) is restarted at most
///     max_restarts_after_write_failure times (a passing I/O error may clear; a full disk does
///     not heal by restarting), then it stays down.
///   - The k-th restart waits first_backoff * 2^(k-1) (capped at max_backoff) after the crash was
///     seen. The wait never blocks: the child sits in kRestartPending and a later Poll() launches
///     it once it is due.
///   - It is restarted at most max_restarts_per_process times; then it stays down.
///   - Crash loop: crash_loop_crashes crashes in a row, each within crash_loop_window of its own
///     launch, mean a process that cannot even start. It is not restarted again.
/// What the run makes of a process that stays down is the caller's choice, except for two cases
/// that Unrecoverable() reports: any process in a crash loop, and a `required` process (one the
/// run cannot go on without) that ended non-zero and will not be restarted. An agent, for
/// instance, is not required: after isolated crashes have used up its restarts the run goes on
/// without it (the world holds its robot), but an agent that crashes at every start is a crash
/// loop.
///
/// Last words: every child gets a pipe on fd cli::kFailureNoteFd (cli/failure_note.hpp), and the
/// line it leaves there before it exits (why it fails) is kept as LastWords(): the reason reaches
/// `swarm run`'s output even when the child's log file is on a full disk.
///
/// Orphans: every child sets prctl(PR_SET_PDEATHSIG, SIGKILL) right after fork and then checks
/// that its parent is still the supervisor (the parent may have died between fork and prctl), so
/// no child survives the orchestrator, even a kill -9 of it.
///
/// Signals: the supervisor owns no signal handler and no global flag. SignalWatch blocks SIGINT
/// and SIGTERM in the orchestrator and reads them from a signalfd; children get the default mask
/// and dispositions back before exec. Each child runs in its own process group, so a terminal's
/// Ctrl-C reaches the orchestrator alone and the run stops in order.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace swarm::orchestrator {

/// One process to launch.
struct ProcessSpec {
  std::string name;                       ///< e.g. "world", "agent_3"; names the log file
  std::vector<std::string> argv;          ///< argv[0] is the executable path
  std::vector<std::string> extra_env;     ///< "KEY=VALUE" entries added to the parent's environment
  std::filesystem::path log_file;         ///< stdout and stderr go here (appended)
  bool restart_on_crash{false};           ///< restart when it crashes (see the policy above)
  std::vector<std::string> restart_args;  ///< appended to argv on a restart (e.g. "--rejoin")
  bool required{false};  ///< the run cannot go on once it is down for good (Unrecoverable())
};

struct SupervisorConfig {
  int max_restarts_per_process{3};  ///< a process that crashes more often stays down
  std::chrono::milliseconds first_backoff{100};  ///< wait before the first restart; doubles
  std::chrono::milliseconds max_backoff{2000};   ///< longest wait before a restart
  int crash_loop_crashes{3};                     ///< early crashes in a row that make a loop
  std::chrono::milliseconds crash_loop_window{2000};  ///< a crash this soon after launch is early
  int max_restarts_after_write_failure{1};  ///< restarts of a child that exited kExitCannotWrite
};

/// What happened to a child, as seen by Poll(). kCrashed: it died by a signal or exited non-zero
/// (ExitStatus() tells which) and is not (or no longer) going to be restarted.
enum class ChildState { kRunning, kRestartPending, kExited, kCrashed };

/// Why a crashed child stays down.
enum class GiveUp {
  kNone,            ///< it has not crashed, or it may not be restarted, or shutdown cancelled it
  kFinalStatus,     ///< it exited 2 or 3
  kRestartsUsedUp,  ///< max_restarts_per_process restarts were not enough
  kCrashLoop,       ///< crash_loop_crashes early crashes in a row
  kCannotWrite,     ///< it exited kExitCannotWrite once more than it may be restarted for
};

class Supervisor {
 public:
  explicit Supervisor(SupervisorConfig config = {});
  /// Kills (SIGKILL) and reaps every child still running; closes their failure-note pipes.
  ~Supervisor();
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  /// Starts a process; returns its index. Throws std::runtime_error if fork fails. A failing
  /// exec shows up as exit status 127 in the log and in Poll().
  int Spawn(ProcessSpec spec);

  /// Reaps children that ended and applies the restart policy: a crashed child that is to be
  /// restarted becomes kRestartPending and is launched by the first Poll() after its backoff.
  /// With `allow_restart` false nothing is launched and pending restarts are cancelled (the
  /// child stays kCrashed). Never blocks.
  void Poll(bool allow_restart);

  ChildState State(int index) const { return children_.at(index).state; }
  /// Exit code (>= 0) or -signal of a child that ended (the last end of a restarted one); 0
  /// while running.
  int ExitStatus(int index) const { return children_.at(index).status; }
  pid_t Pid(int index) const { return children_.at(index).pid; }
  const std::string& Name(int index) const { return children_.at(index).spec.name; }
  const std::filesystem::path& LogFile(int index) const {
    return children_.at(index).spec.log_file;
  }
  int NumChildren() const { return static_cast<int>(children_.size()); }
  /// Total restarts performed so far, and those of one child.
  int Restarts() const { return restarts_; }
  int RestartsOf(int index) const { return children_.at(index).restarts; }
  GiveUp GaveUp(int index) const { return children_.at(index).give_up; }
  /// The failure note the child left at its last end (cli/failure_note.hpp), e.g. "cannot write
  /// RUN/episodes.csv: No space left on device"; empty if none, or while it runs.
  const std::string& LastWords(int index) const { return children_.at(index).last_words; }
  /// Why a child stays down, in words for a message (e.g. "crashed 3 times in a row within
  /// 2000 ms of its start"), followed by ": " and its LastWords() when it left some; empty
  /// while it runs or may still be restarted.
  std::string GiveUpReason(int index) const;
  /// The first child the run cannot go on without: one in a crash loop, or a `required` one
  /// that is kCrashed. nullopt when there is none.
  std::optional<int> Unrecoverable() const;
  /// True when no child is running or waiting for a restart.
  bool AllEnded() const;
  /// The indices of the children running now.
  std::vector<int> Running() const;

  /// Waits up to `timeout` for every child to end by itself (polling, no restarts).
  bool WaitAll(std::chrono::milliseconds timeout);
  /// SIGTERM to every running child, up to `grace` to end, then SIGKILL; reaps all.
  void TerminateAll(std::chrono::milliseconds grace);

 private:
  using Clock = std::chrono::steady_clock;
  struct Child {
    ProcessSpec spec;
    pid_t pid{-1};
    ChildState state{ChildState::kRunning};
    int status{0};
    int restarts{0};
    Clock::time_point launched;
    Clock::time_point restart_due;  ///< when kRestartPending
    int early_crashes{0};           ///< crashes in a row within crash_loop_window of launch
    int write_failures{0};          ///< ends with kExitCannotWrite
    GiveUp give_up{GiveUp::kNone};
    int note_fd{-1};                ///< read end of the failure-note pipe while it runs
    std::string last_words;
  };
  /// Reads and closes the failure-note pipe of a child that ended.
  static void TakeLastWords(Child* c);
  /// Forks and execs the child; sets c->pid, c->launched and c->note_fd.
  void Launch(Child* c, bool is_restart);
  /// A child seen ended with `status`: decides between restart pending and staying down.
  void Ended(Child* c, int status, Clock::time_point now);
  std::chrono::milliseconds Backoff(int restarts_done) const;

  SupervisorConfig config_;
  std::vector<Child> children_;
  int restarts_{0};
};

/// Runs a helper program to completion (stdout/stderr to `log_file`) and returns its exit code,
/// or -1 if it could not be started or was killed by a signal. Used for the plotting script.
int RunToCompletion(const std::vector<std::string>& argv, const std::filesystem::path& log_file);

/// Blocks SIGINT and SIGTERM for this process (call before any thread starts, i.e. before DDS)
/// and lets the caller poll for them through a signalfd.
class SignalWatch {
 public:
  SignalWatch();
  ~SignalWatch();
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;
  /// The signal received since the last call (SIGINT or SIGTERM), or 0. Never blocks.
  int Pending() const;

 private:
  int fd_{-1};
};

}  // namespace swarm::orchestrator
