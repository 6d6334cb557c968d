#pragma once
/// A child process's last words to the `swarm run` that supervises it: one line saying why it
/// fails (e.g. "cannot write RUN/trajectories.csv: No space left on device"), handed over through
/// a pipe that the supervisor opens for every child (orchestrator/supervisor.hpp), so that the
/// reason reaches the user even when the child's log file is on the disk that is full.
///
/// The supervisor puts the pipe's write end on file descriptor kFailureNoteFd and sets
/// kFailureNoteEnv=<that number> in the child's environment. A process started any other way has
/// no such variable, and LeaveFailureNote does nothing.

#include <string_view>

namespace swarm::cli {

inline constexpr int kFailureNoteFd = 3;
inline constexpr const char* kFailureNoteEnv = "SWARM_FAILURE_NOTE_FD";
/// The most of a note the supervisor keeps [bytes] (a pipe write this short is atomic).
inline constexpr int kMaxFailureNoteBytes = 1024;

/// Writes `line` (and a newline; cut to kMaxFailureNoteBytes) to the failure-note pipe when this
/// process has one. Never throws; an error is ignored (the line also goes to the log).
void LeaveFailureNote(std::string_view line);

}  // namespace swarm::cli
