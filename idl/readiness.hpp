#pragma once
/// The readiness wait before a node ticks (docs/architecture.md §6, "Readiness barrier"): the
/// world waits until every agent is matched and has announced itself and START has arrived; an
/// agent process until each robot's endpoints are matched (then the robot announces itself).
/// One loop for both:
///
///   check; done when ready or when STOP arrived;
///   give up at runtime.discovery_timeout_s (the caller says what is missing);
///   otherwise block up to kReadinessPoll and check again.
///
/// Matched counts are polled: a change of them does not wake a read-condition waitset, so the
/// poll bounds how late a match is seen. 5 ms: a restarted agent rejoins a running world through
/// this wait (docs/benchmarks_faults.md), and a poll costs a few status reads per robot.
///
/// The node is any type with these members:
///   Readiness Check();         kReady, kStopped, or kWaiting (not yet)
///   void Block(Duration d);    blocks up to d, or until a sample arrived (a waitset)
///   TimePoint Now();           the node's clock (steady_clock; a counter in tests)

#include <algorithm>
#include <chrono>

namespace swarm::wire {

enum class Readiness {
  kWaiting,   ///< Check(): not yet
  kReady,     ///< everything expected is matched (and announced)
  kStopped,   ///< the orchestrator's STOP arrived first
  kTimedOut,  ///< AwaitReadiness(): the deadline came first
};

inline constexpr auto kReadinessPoll = std::chrono::milliseconds(5);

/// Checks until the node is ready or stopped (returns that) or `deadline` passes (kTimedOut);
/// checks at least once, even with a deadline already past.
template <class Node, class TimePoint>
Readiness AwaitReadiness(Node& node, TimePoint deadline) {
  for (;;) {
    const Readiness r = node.Check();
    if (r != Readiness::kWaiting) return r;
    const TimePoint now = node.Now();
    if (now >= deadline) return Readiness::kTimedOut;
    node.Block(std::min<typename TimePoint::duration>(kReadinessPoll, deadline - now));
  }
}

}  // namespace swarm::wire
