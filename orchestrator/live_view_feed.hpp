#pragma once
/// The hand-over between a running run and its live view (orchestrator/live_view.hpp): the run's
/// thread offers every world snapshot, the view's HTTP thread reads the newest one kept. The run
/// pays for a copy of the bodies at most once per kMinPeriod (about 1 us for 8 bodies), and a
/// clock read on the other ticks; it never waits for the reader longer than that copy.
///
/// Taps: in process, InprocOptions::on_snapshot (every tick of the in-process runner); over DDS,
/// the orchestrator's best-effort world_state monitor reader (orchestrator/run_node.cpp), which
/// already exists for the progress line, so the world process does no extra work at all.

#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

#include "core/formation/types.hpp"

namespace swarm::orchestrator {

/// One streamed tick: what the live page draws. bodies[3 * id + {0, 1, 2}] = x [m], y [m],
/// heading [rad] (world frame), exactly the doubles of that tick's world_state.
struct LiveFrame {
  int episode{0};
  int tick{0};
  core::formation::EpisodeEnd end{core::formation::EpisodeEnd::kNone};
  std::uint32_t policy_version{0};  ///< as world_state: smallest version applied this episode
  std::vector<double> bodies;
  std::vector<core::formation::BodyKind> kinds;  ///< per body
};

class LiveFeed {
 public:
  /// The newest frame kept is at most this old when the run is faster (the page polls at 10 Hz).
  static constexpr std::chrono::milliseconds kMinPeriod{5};

  /// Keeps `snapshot` if kMinPeriod has passed since the last one kept, or it ends an episode (so
  /// the page sees every episode's outcome frame when the run is slow enough to be watched).
  void Offer(const core::formation::WorldSnapshot& snapshot);
  /// The newest frame kept; none before the first Offer.
  std::optional<LiveFrame> Latest() const;

 private:
  std::chrono::steady_clock::time_point last_kept_{};
  mutable std::mutex mutex_;
  std::optional<LiveFrame> latest_;  ///< guarded by mutex_
  LiveFrame spare_;                  ///< filled outside the lock, then swapped in
};

}  // namespace swarm::orchestrator
