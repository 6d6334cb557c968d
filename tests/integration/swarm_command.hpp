#pragma once
/// Test helper: the `swarm` executable of this build, run as the integration tests run it.

#include <chrono>
#include <string>
#include <vector>

#include "process_runner.hpp"

namespace swarm::integration {

/// The folder of this build's executables, and its `swarm` (BNL_BINARY_DIR: the test target's
/// compile definition).
inline const std::string kBin = std::string(BNL_BINARY_DIR) + "/bin/";
inline const std::string kSwarm = kBin + "swarm";

/// build/bin/swarm with `args` and `--progress off` appended, killed after `timeout`.
ProcessResult Swarm(const std::vector<std::string>& args,
                    std::chrono::seconds timeout = std::chrono::seconds(180));

}  // namespace swarm::integration
