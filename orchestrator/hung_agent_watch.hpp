#pragma once
/// The hung-agent watch (docs/architecture.md §6, "Faults"): which agent processes of a DDS run
/// are hung, so that they are killed and the supervisor restarts them (--rejoin). Polled by the
/// orchestrator's watch loop (orchestrator/run_node.cpp) every 20 ms. A process is hung when
///  1. stopped: the kernel holds it stopped (SIGSTOP: state T in /proc/<pid>/stat) for 100 ms. A
///     stopped process cannot answer whatever the load. A debugger's trace stop (t) is left
///     alone, by every rule;
///  2. no progress (a deadlock or a livelock while it runs): it has answered a tick since it
///     started, the world has waited for its answer to a tick (> 0 of an episode with a learned
///     policy, whose agents may wait for a model at tick 0) for
///     NoProgressAfter (its neighbour wait, runtime.neighbour_timeout_ms, the longest a healthy
///     agent waits before it answers, + 150 ms), and in that time it had the CPU to answer: its
///     threads waited less than a quarter of it for a CPU, or ran for an eighth of it (a
///     livelock; an answer takes a few ms), from /proc/<pid>/task/*/schedstat. An agent starved
///     by a busy machine is late, not hung: it gets a new window. Its answers are read from the
///     file its process updates per answered tick (idl/files/agent_progress.hpp);
///  3. held: the world has flagged one of its robots held (not answering) for 1500 ms. The
///     backstop for what rule 2 leaves out: a learned policy's tick 0, agents
///     on other hosts (no progress file here), starved agents, and agents of a build without the
///     progress file. Long enough for a restart's discovery: the world flags a replaced agent's
///     robots until it has rejoined.

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "idl/files/agent_progress.hpp"
#include "orchestrator/supervisor.hpp"

namespace swarm::orchestrator {

using WatchClock = std::chrono::steady_clock;

inline constexpr auto kStoppedAgentAfter = std::chrono::milliseconds(100);
inline constexpr auto kHeldAgentAfter = std::chrono::milliseconds(1500);
/// Rule 2's margin over the neighbour wait: the answer's own work and the watch's poll period.
inline constexpr auto kNoProgressMargin = std::chrono::milliseconds(150);

/// Rule 2's wait for a run: runtime.neighbour_timeout_ms + kNoProgressMargin.
WatchClock::duration NoProgressAfter(const core::config::RunConfig& config);
/// Whether rule 2 judges an episode's tick 0: not with a learned policy (its agents may wait
/// there for the episode's model, up to learning.sync_timeout_s).
bool JudgesTickZero(const core::config::RunConfig& config);

/// CPU time of all of a process's threads so far [ns]: on a CPU, and runnable waiting for one.
struct ThreadTimes {
  std::int64_t run_ns{0};
  std::int64_t wait_ns{0};
};

/// Rule 2 for one agent process, fed one poll at a time (pure: times and readings are passed).
class NoProgressRule {
 public:
  /// after: the window (NoProgressAfter); judge_tick_zero: whether an episode's tick 0 is
  /// judged (not with a learned policy: JudgesTickZero).
  NoProgressRule(WatchClock::duration after, bool judge_tick_zero)
      : after_(after), judge_tick_zero_(judge_tick_zero) {}

  /// One poll at `now`: the tick the world waits for (nullopt between episodes, at the run's
  /// end, or before the first world_state), the newest tick the process answered (nullopt:
  /// none, or no progress file) and a reader of its threads' CPU times (read only at a
  /// window's start and end). True when the process is hung by rule 2.
  bool Hung(WatchClock::time_point now, std::optional<runfiles::TickPosition> awaited,
            std::optional<runfiles::TickPosition> answered,
            const std::function<ThreadTimes()>& thread_times);

 private:
  WatchClock::duration after_;
  bool judge_tick_zero_;
  bool seen_{false};
  std::optional<runfiles::TickPosition> first_;  // the answer seen at the process's first poll
  bool answering_{false};                        // it has answered since it started
  std::optional<runfiles::TickPosition> last_;
  std::optional<WatchClock::time_point> behind_since_;
  ThreadTimes at_start_;
};

/// Whether the kernel holds `pid` stopped by a signal (state T; not t, a debugger's stop).
bool IsStopped(pid_t pid);
/// Whether `pid` is held by a debugger (state t).
bool IsTraced(pid_t pid);
/// The CPU times of all of `pid`'s threads so far (schedstat's first two fields); zeros when
/// unreadable.
ThreadTimes ReadThreadTimes(pid_t pid);

/// The watch's memory between polls, per agent process (by supervisor index) and robot.
struct HungAgentWatch {
  /// Since when each robot has been flagged held without a break (rule 3); run_node.cpp fills
  /// it from its monitor view of world_state.
  std::vector<std::optional<WatchClock::time_point>> held_since;
  /// The tick the world waits for (rule 2), from the same view.
  std::optional<runfiles::TickPosition> awaited;
  std::vector<std::optional<WatchClock::time_point>> stopped_since;
  std::vector<pid_t> pid;
  std::vector<NoProgressRule> no_progress;
};

/// Kills the hung agent processes while they run (a dead one is the supervisor's business); a
/// process goes with all its robots, as they come back together. `out_dir`: the run folder
/// (its logs/<process>.progress files). Returns how many it killed.
int KillHungAgents(const core::config::RunConfig& config, const std::filesystem::path& out_dir,
                   Supervisor& supervisor, HungAgentWatch* watch);

/// The progress file of an agent process (by its name, AgentProcess::name) in a run folder.
std::filesystem::path ProgressFile(const std::filesystem::path& out_dir, const std::string& name);

}  // namespace swarm::orchestrator
