#pragma once
/// Saving a learner's run checkpoints (checkpoint.hpp WriteRunCheckpoints) as one of the run's
/// result writes: a failure of it is a runfiles::WriteError (idl/files/file_write.hpp), so the
/// DDS learner exits cli::kExitCannotWrite and the in-process run fails with the reason, instead of
/// training on without checkpoints. Shared by learner_node.cpp and the in-process runner.

#include <filesystem>

#include "core/config/run_config.hpp"
#include "learner/learner.hpp"

namespace swarm::learner {

/// WriteRunCheckpoints; any std::runtime_error of it is rethrown as runfiles::WriteError
/// "checkpoint not written: " + its message (which names the file and the reason).
void SaveRunCheckpoints(const std::filesystem::path& run_dir, const core::config::RunConfig& config,
                        const Learner& learner);

}  // namespace swarm::learner
