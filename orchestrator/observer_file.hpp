#pragma once
/// RUN_DIR/observe.json: what a tool needs to look into a running run (docs/run_folder.md), for
/// a DDS run and an in-process run with --watch. The orchestrator writes it when the run starts (atomically) and removes it when the run ends, so
/// it exists exactly while the run does (a run killed with SIGKILL leaves it behind: a reader
/// checks that `pid` is alive and still the run's).
///   {"pid": the orchestrator's pid,
///    "transport": "dds" | "inproc",
///    "live_view": "http://127.0.0.1:P/" (with --watch) | null,
///    "dds": null (in process) | {
///      "domain_id": the run's DDS domain,
///      "network_namespace": "/proc/<pid>/ns/net" (a private namespace) | null (the host's),
///      "run_id": the run id of its samples, as text (a uint64),
///      "robots": formation robots,
///      "secure": DDS Security on,
///      "observer_cyclone_xml": the Cyclone config of an observer participant (loopback rules,
///                              and with security the observer identity's files)}}
/// Readers: `swarm topics`, `swarm echo` (orchestrator/topic_echo.hpp) and the live-view test.

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace swarm::orchestrator {

struct ObservedDds {
  int domain_id{0};
  std::string network_namespace;  ///< "" = the host's namespace
  std::uint64_t run_id{0};
  int robots{0};
  bool secure{false};
  std::string observer_cyclone_xml;
};

struct ObserverInfo {
  pid_t pid{0};
  std::string transport;
  std::string live_view;  ///< "" without --watch
  std::optional<ObservedDds> dds;
};

/// A run folder with no observe.json (no run is running there), or a malformed one. what()
/// names the file and the problem.
class ObserverFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::filesystem::path ObserverFilePath(const std::filesystem::path& run_dir);

/// Reads RUN_DIR/observe.json. Throws ObserverFileError when it is missing, malformed, or names
/// a pid that no longer runs.
ObserverInfo ReadObserverFile(const std::filesystem::path& run_dir);

/// Writes RUN_DIR/observe.json now and removes it when destroyed.
class ObserverFile {
 public:
  /// Throws runfiles::WriteError when it cannot be written.
  ObserverFile(const std::filesystem::path& run_dir, const ObserverInfo& info);
  ~ObserverFile();
  ObserverFile(const ObserverFile&) = delete;
  ObserverFile& operator=(const ObserverFile&) = delete;

 private:
  std::filesystem::path path_;
};

}  // namespace swarm::orchestrator
