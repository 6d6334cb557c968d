#pragma once
/// The tick schedule of realtime mode (runtime.mode realtime, world_sim/world_node.hpp): tick k's
/// world_state goes out at its slot, its commands are collected until the next slot one period
/// (1 / runtime.tick_hz) later, and tick k + 1 goes out at that slot.
///
/// Overruns: a tick that starts late (a slow step, the tick-0 model wait of sync learning, a
/// recovered world's first tick, a stalled process) would leave every later slot in the past if
/// the schedule kept its phase, and the world would then step tick after tick without waiting
/// for a single command (it did before issue 21). Instead, a tick that starts half a period or
/// more after its slot restarts the schedule at its own start: it gets a whole period, the missed
/// slots are dropped (not caught up), and the overrun is counted. A tick that starts less late
/// keeps the phase (so the rate stays exact) and still gets more than half a period.
///
/// Times are passed in, never read here: steady_clock in the world, made-up times in tests.

#include <chrono>
#include <cstdint>

namespace swarm::wire {

class RealtimeClock {
 public:
  using Duration = std::chrono::steady_clock::duration;
  using TimePoint = std::chrono::steady_clock::time_point;

  /// `period` > 0. Throws std::invalid_argument otherwise.
  explicit RealtimeClock(Duration period);

  /// A tick starts (its world_state goes out) at `now`, at or after the previous deadline.
  /// Returns its deadline: the next slot, at least half a period after `now`.
  TimePoint StartTick(TimePoint now);
  /// The deadline of the tick started last: when the next tick is due.
  TimePoint Deadline() const { return deadline_; }
  /// Ticks that started half a period or more late and restarted the schedule.
  std::uint64_t Overruns() const { return overruns_; }
  Duration Period() const { return period_; }

 private:
  Duration period_;
  bool started_{false};
  TimePoint deadline_{};
  std::uint64_t overruns_{0};
};

}  // namespace swarm::wire
