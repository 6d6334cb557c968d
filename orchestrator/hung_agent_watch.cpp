#include "orchestrator/hung_agent_watch.hpp"

#include <signal.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>

#include "orchestrator/launch_plan.hpp"

namespace swarm::orchestrator {

namespace {

// The state letter of `pid` in /proc/<pid>/stat, or 0. "pid (comm) state ...": comm may hold
// spaces and parentheses; the state follows the last ')'.
char ProcessState(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  std::getline(in, stat);
  const std::size_t paren = stat.rfind(')');
  return paren != std::string::npos && paren + 2 < stat.size() ? stat[paren + 2] : '\0';
}

std::int64_t Ms(WatchClock::duration d) {
  return std::chrono::duration_cast<std::chrono::milliseconds>(d).count();
}

void KillAgent(Supervisor& supervisor, int index, const std::string& why) {
  std::cerr << "swarm: " << supervisor.Name(index) << " (pid " << supervisor.Pid(index) << ") "
            << why << "; killing it so that it is restarted\n";
  kill(supervisor.Pid(index), SIGKILL);
}

}  // namespace

WatchClock::duration NoProgressAfter(const core::config::RunConfig& config) {
  return std::chrono::milliseconds(config.runtime.neighbour_timeout_ms) + kNoProgressMargin;
}

bool JudgesTickZero(const core::config::RunConfig& config) {
  return !core::config::IsLearned(config.run.policy);
}

bool NoProgressRule::Hung(WatchClock::time_point now, std::optional<runfiles::TickPosition> awaited,
                          std::optional<runfiles::TickPosition> answered,
                          const std::function<ThreadTimes()>& thread_times) {
  // The file may still hold the answer of the process this one replaced: only a change since
  // the first poll is this process's own.
  if (!seen_) {
    seen_ = true;
    first_ = answered;
  }
  if (answered != first_) answering_ = true;
  if (answered != last_) {
    last_ = answered;
    behind_since_.reset();  // progress: a new window
  }
  const bool behind = answering_ && awaited && (awaited->tick > 0 || judge_tick_zero_) &&
                      answered && *answered < *awaited;
  if (!behind) {
    behind_since_.reset();
    return false;
  }
  if (!behind_since_) {
    behind_since_ = now;
    at_start_ = thread_times();
    return false;
  }
  const WatchClock::duration waited = now - *behind_since_;
  if (waited < after_) return false;
  const ThreadTimes times = thread_times();
  const std::int64_t window_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(waited).count();
  const bool ran = (times.run_ns - at_start_.run_ns) * 8 >= window_ns;
  const bool starved = (times.wait_ns - at_start_.wait_ns) * 4 >= window_ns;
  if (starved && !ran) {
    behind_since_ = now;  // late for want of a CPU: a new window
    at_start_ = times;
    return false;
  }
  return true;
}

bool IsStopped(pid_t pid) { return ProcessState(pid) == 'T'; }

bool IsTraced(pid_t pid) { return ProcessState(pid) == 't'; }

ThreadTimes ReadThreadTimes(pid_t pid) {
  ThreadTimes total;
  std::error_code ec;
  const std::filesystem::path tasks = "/proc/" + std::to_string(pid) + "/task";
  for (const auto& task : std::filesystem::directory_iterator(tasks, ec)) {
    std::ifstream in(task.path() / "schedstat");
    std::int64_t run_ns = 0;
    std::int64_t wait_ns = 0;
    if (in >> run_ns >> wait_ns) {
      total.run_ns += run_ns;
      total.wait_ns += wait_ns;
    }
  }
  return total;
}

std::filesystem::path ProgressFile(const std::filesystem::path& out_dir, const std::string& name) {
  return out_dir / "logs" / (name + ".progress");
}

int KillHungAgents(const core::config::RunConfig& config, const std::filesystem::path& out_dir,
                   Supervisor& supervisor, HungAgentWatch* w) {
  const auto n = static_cast<std::size_t>(supervisor.NumChildren());
  const WatchClock::duration no_progress_after = NoProgressAfter(config);
  w->stopped_since.resize(n);
  w->pid.resize(n, 0);
  const NoProgressRule fresh(no_progress_after, JudgesTickZero(config));
  w->no_progress.resize(n, fresh);
  const auto forget = [&](int index) {
    for (std::size_t robot = 0; robot < w->held_since.size(); ++robot) {
      if (AgentIndex(config, static_cast<int>(robot)) == index) w->held_since[robot].reset();
    }
  };
  // Rule 2 reads local files and /proc: not for a run on several hosts.
  const bool local = config.hosts.machines.empty();
  int killed = 0;
  const WatchClock::time_point now = WatchClock::now();
  const int robots = core::config::RobotCount(config.scenario);
  for (int index = AgentIndex(config, 0); index <= AgentIndex(config, robots - 1); ++index) {
    const auto u = static_cast<std::size_t>(index);
    if (supervisor.State(index) != ChildState::kRunning) {
      w->stopped_since[u].reset();
      continue;
    }
    const pid_t pid = supervisor.Pid(index);
    if (w->pid[u] != pid) {  // a new process: rule 2 starts afresh
      w->pid[u] = pid;
      w->no_progress[u] = fresh;
    }
    const char state = ProcessState(pid);
    if (state == 't') continue;  // a debugger holds it
    if (state != 'T') {
      w->stopped_since[u].reset();
      const std::optional<runfiles::TickPosition> answered =
          local ? runfiles::ReadProgress(ProgressFile(out_dir, supervisor.Name(index)))
                : std::nullopt;
      if (!w->no_progress[u].Hung(now, w->awaited, answered,
                                  [&] { return ReadThreadTimes(pid); })) {
        continue;
      }
      KillAgent(supervisor, index,
                "has answered no tick for " + std::to_string(Ms(no_progress_after)) +
                    " ms while the world waited for it and it was not short of CPU "
                    "(deadlocked or livelocked)");
    } else {
      if (!w->stopped_since[u]) w->stopped_since[u] = now;
      if (now - *w->stopped_since[u] < kStoppedAgentAfter) continue;
      KillAgent(supervisor, index,
                "has been stopped (SIGSTOP) for " + std::to_string(Ms(kStoppedAgentAfter)) + " ms");
      w->stopped_since[u].reset();
    }
    forget(index);
    ++killed;
  }
  for (std::size_t robot = 0; robot < w->held_since.size(); ++robot) {
    const int index = AgentIndex(config, static_cast<int>(robot));
    if (!w->held_since[robot] || index >= supervisor.NumChildren()) continue;
    if (now - *w->held_since[robot] < kHeldAgentAfter) continue;
    if (supervisor.State(index) != ChildState::kRunning) continue;
    KillAgent(supervisor, index,
              "has not answered for " + std::to_string(Ms(kHeldAgentAfter)) + " ms");
    forget(index);
    ++killed;
  }
  return killed;
}

}  // namespace swarm::orchestrator
