#pragma once
/// The wait of one side of the lockstep for the samples of its tick, with a deadline and
/// resends (docs/architecture.md §6, "Lockstep tick"): the world waits for every live robot's
/// command(k), an agent process for its robots' in-neighbour agent_state(k), and between ticks
/// for the next world_state. One loop for all of them:
///
///   take what arrived; stop once every expected sample is in;
///   give up at the deadline (what did not come is held or left out by the caller);
///   while waiting, after every resend interval of silence write the tick's own samples again
///   (world_sim/world_node.hpp, "Resend": Cyclone 0.10 sometimes repairs a lost sample only
///   when its writer writes again; readers take an (episode, tick) once, so a resend changes
///   no result).
///
/// The resend interval is the ResendClock's (idl/resend_clock.hpp): 50 ms, or twice the
/// typical tick when ticks take longer. The barrier owns that clock and counts its resends.
///
/// The node is any type with these members (the DDS endpoints stay in the node's own file):
///   bool Collect();            takes what arrived; true once nothing more is awaited
///   void Resend();             writes the tick's own samples again
///   void Block(Duration d);    blocks up to d, or until a sample may have arrived (a waitset)
///   TimePoint Now();           the node's clock (steady_clock; a counter in tests)

#include <algorithm>
#include <chrono>
#include <cstdint>

#include "idl/resend_clock.hpp"

namespace swarm::wire {

/// How a tick's wait ended.
enum class TickEnd {
  kComplete,  ///< Collect() said every expected sample is in
  kDeadline,  ///< the deadline came first
};

class TickBarrier {
 public:
  using Duration = ResendClock::Duration;
  using TimePoint = std::chrono::steady_clock::time_point;
  /// The deadline of a wait that only ends when its samples are in (between two ticks).
  static constexpr TimePoint kNoDeadline = TimePoint::max();

  /// Waits for the samples of one tick until `deadline` (may already be past: then whatever
  /// arrived is collected once, nothing waits). Resends are timed from the call.
  template <class Node>
  TickEnd Await(Node& node, TimePoint deadline) {
    Begin(node.Now());
    for (;;) {
      if (node.Collect()) return TickEnd::kComplete;
      const TimePoint now = node.Now();
      if (now >= deadline) return TickEnd::kDeadline;
      node.Block(std::min(deadline, ResendIfDue(node, now)) - now);
    }
  }

  /// The same wait in two calls, for a node whose samples are collected on another thread (a
  /// DDS listener, robot_agent/agent_host_node.hpp): Begin(now) when the wait starts (the first
  /// resend is an interval away); the thread that keeps the clock calls ResendIfDue(node, now)
  /// whenever it wakes: it resends once an interval has passed since the start or the last
  /// resend, and returns when the next resend is due. Node needs only Resend().
  void Begin(TimePoint now) { resend_at_ = now + resend_clock_.Interval(); }
  template <class Node>
  TimePoint ResendIfDue(Node& node, TimePoint now) {
    if (now >= resend_at_) {
      node.Resend();
      ++resends_;
      resend_at_ = now + resend_clock_.Interval();
    }
    return resend_at_;
  }

  /// One typical tick took `tick` (the world: publish to the last command; an agent: one
  /// world_state to the next); stretches the resend interval for slow ticks.
  void Observe(Duration tick) { resend_clock_.Observe(tick); }
  Duration ResendInterval() const { return resend_clock_.Interval(); }
  /// Resends made by Await so far.
  std::uint64_t Resends() const { return resends_; }

 private:
  ResendClock resend_clock_;
  TimePoint resend_at_{};  ///< the current wait's next resend
  std::uint64_t resends_{0};
};

}  // namespace swarm::wire
