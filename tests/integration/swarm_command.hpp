#pragma once
/// Test helper: the `swarm` executable of this build, run as the integration tests run it.

#include <chrono>
#include <string>
#include <vector>

#include "process_runner.hpp"

namespace swarm::integration {

/// build/bin/swarm with `args` and `--progress off` appended, killed after `timeout`.
ProcessResult Swarm(const std::vector<std::string>& args,
                    std::chrono::seconds timeout = std::chrono::seconds(180));

}  // namespace swarm::integration
