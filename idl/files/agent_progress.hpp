#pragma once
/// An agent process's progress, as the orchestrator's hung-agent watch reads it
/// (orchestrator/hung_agent_watch.hpp): the newest tick the process answered, in a file of its
/// own (`logs/<process>.progress`, 8 bytes) that the agent maps into memory and updates with one
/// atomic store per answered tick, and the orchestrator reads with one pread per poll. A file,
/// not DDS: it costs the agent's tick nothing measurable and the watch reads it even when the
/// agent's DDS threads are stuck.
///
/// Layout: one little-endian u64, (episode + 1) << 32 | tick; 0 = no tick answered yet (a
/// process that is still discovering, or was just restarted: each start empties the file).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace swarm::runfiles {

/// An (episode, tick) of the run (episode >= 0, tick >= 0).
struct TickPosition {
  int episode{0};
  int tick{0};
  auto operator<=>(const TickPosition&) const = default;
};

/// The agent's side: creates (or empties) the file, writes its 8 bytes (so that a full disk
/// fails here, not as a SIGBUS on the mapped page later) and maps it. Not copyable; unmaps on
/// destruction. A beacon that could not be made does nothing; Error() says why (the agent logs
/// it: the watch then falls back to its slow rule for this process, nothing else changes).
class ProgressBeacon {
 public:
  explicit ProgressBeacon(const std::filesystem::path& path);
  ~ProgressBeacon();
  ProgressBeacon(const ProgressBeacon&) = delete;
  ProgressBeacon& operator=(const ProgressBeacon&) = delete;

  /// Empty when the beacon works; else "cannot write FILE: REASON (STEP)".
  const std::string& Error() const { return error_; }
  /// The process has answered `tick` (one relaxed atomic store: a reader sees it at once).
  void Answered(TickPosition tick);

 private:
  std::uint64_t* word_{nullptr};
  std::string error_;
};

/// The newest tick the process of `path` answered; nullopt when it answered none yet or the
/// file cannot be read (missing: an agent on another host, or not started yet).
std::optional<TickPosition> ReadProgress(const std::filesystem::path& path);

}  // namespace swarm::runfiles
