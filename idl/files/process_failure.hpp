#pragma once
/// How a run's process (swarm-world, swarm-learner, swarm-agent) ends on an exception that its
/// main catches: one rule for all of them, so that `swarm run` can tell a process that cannot
/// write its results from one that crashed, and can say why (orchestrator/supervisor.hpp).

#include <exception>
#include <string_view>

namespace swarm::runfiles {

/// Leaves "PROGRAM: what()" as the process's failure note (cli/failure_note.hpp) and returns its
/// exit status: cli::kExitCannotWrite for a WriteError (idl/files/file_write.hpp), else
/// cli::kExitRunFailure. The caller logs the error and returns the status from main.
int FailureExitStatus(std::string_view program, const std::exception& error);

}  // namespace swarm::runfiles
