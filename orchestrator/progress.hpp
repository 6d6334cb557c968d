#pragma once
/// The live progress line of `swarm run` (episode, ticks/s, collisions), redrawn in place on
/// stderr at most every 250 ms, and only when stderr is a terminal (or forced on).

#include <chrono>
#include <cstdint>
#include <string>

namespace swarm::orchestrator {

class ProgressLine {
 public:
  /// mode: "auto" (on iff stderr is a terminal), "on", "off".
  ProgressLine(const std::string& mode, int episodes);
  /// Reports the latest tick seen: episode index, total ticks so far, collision episodes so far.
  void Update(int episode, std::int64_t total_ticks, int collisions);
  /// Ends the line (newline) if anything was drawn.
  void Finish();
  bool Enabled() const { return enabled_; }

 private:
  bool enabled_;
  int episodes_;
  bool drawn_{false};
  std::chrono::steady_clock::time_point last_draw_;
  std::int64_t last_ticks_{0};
};

}  // namespace swarm::orchestrator
