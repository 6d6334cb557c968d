#pragma once
/// `swarm topics RUN_DIR` and `swarm echo RUN_DIR TOPIC [--count N] [--robot I] [--secure]`:
/// observe a running DDS run the way `ros2 topic list/echo` does. Both read RUN_DIR/observe.json
/// (orchestrator/observer_file.hpp), join the run's network namespace (setns; needs the same
/// privilege the run used to make it) and its DDS domain with the observer's Cyclone config
/// (loopback rules; with --secure the read-only observer identity the run issued), and create
/// readers only: best-effort, volatile, so they never slow a writer down or change what the run
/// does. Call before any thread exists (setns changes the calling thread only).
///
/// topics: one JSON line per topic of the run: {"topic", "type", "partitions", "writers" (matched
/// after a discovery wait of kDiscoveryWait), "description"}.
/// echo: one JSON line per sample, the IDL fields by name (sequences of experience and policy as
/// their lengths), until --count samples, the run's end, or SIGINT/SIGTERM.

#include <chrono>
#include <filesystem>
#include <ostream>
#include <string>

#include "orchestrator/supervisor.hpp"
#include "orchestrator/topic_echo.hpp"

namespace swarm::orchestrator {

/// How long `swarm topics` waits for the run's writers to be discovered before it counts them
/// (a run on one host discovers in well under a second, DDS.md).
inline constexpr std::chrono::milliseconds kDiscoveryWait{2000};

/// Returns the exit status (0). Throws ObserverFileError (no running run there),
/// std::invalid_argument (an option that does not fit the run), std::runtime_error (cannot join
/// the namespace or the domain).
int ListTopics(const std::filesystem::path& run_dir, bool secure, std::ostream& out);
int EchoTopic(const std::filesystem::path& run_dir, const std::string& topic,
              const EchoOptions& options, const SignalWatch& signals, std::ostream& out);

}  // namespace swarm::orchestrator
