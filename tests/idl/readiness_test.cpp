#include "idl/readiness.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <vector>

namespace swarm::wire {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

// A node on a made-up clock that becomes ready (or stopped) at a given time; Block() advances
// the clock by the whole wait (matched counts do not wake a waitset).
struct FakeNode {
  Readiness Check() {
    ++checks;
    if (stopped_at && now >= start + *stopped_at) return Readiness::kStopped;
    if (ready_at && now >= start + *ready_at) return Readiness::kReady;
    return Readiness::kWaiting;
  }
  void Block(Clock::duration d) {
    EXPECT_GT(d, Clock::duration::zero());
    EXPECT_LE(d, kReadinessPoll);
    now += d;
  }
  Clock::time_point Now() const { return now; }

  Clock::time_point start{Clock::time_point{} + std::chrono::seconds(10)};
  Clock::time_point now{start};
  std::optional<milliseconds> ready_at;
  std::optional<milliseconds> stopped_at;
  int checks{0};
};

TEST(Readiness, ReadyAtOnceChecksOnce) {
  FakeNode node;
  node.ready_at = milliseconds(0);
  EXPECT_EQ(AwaitReadiness(node, node.start + milliseconds(100)), Readiness::kReady);
  EXPECT_EQ(node.checks, 1);
}

TEST(Readiness, AMatchIsSeenWithinOnePoll) {
  FakeNode node;
  node.ready_at = milliseconds(37);
  EXPECT_EQ(AwaitReadiness(node, node.start + milliseconds(1000)), Readiness::kReady);
  EXPECT_GE(node.now, node.start + milliseconds(37));
  EXPECT_LT(node.now, node.start + milliseconds(37) + kReadinessPoll);
}

TEST(Readiness, StopEndsTheWait) {
  FakeNode node;
  node.stopped_at = milliseconds(12);
  EXPECT_EQ(AwaitReadiness(node, node.start + milliseconds(1000)), Readiness::kStopped);
}

TEST(Readiness, TimesOutAtTheDeadlineNotAfterIt) {
  FakeNode node;
  node.ready_at = milliseconds(5000);
  EXPECT_EQ(AwaitReadiness(node, node.start + milliseconds(23)), Readiness::kTimedOut);
  EXPECT_EQ(node.now, node.start + milliseconds(23));
}

TEST(Readiness, ADeadlineAlreadyPastStillChecksOnce) {
  FakeNode node;
  node.ready_at = milliseconds(0);
  EXPECT_EQ(AwaitReadiness(node, node.start - milliseconds(1)), Readiness::kReady);
  FakeNode late;
  EXPECT_EQ(AwaitReadiness(late, late.start - milliseconds(1)), Readiness::kTimedOut);
  EXPECT_EQ(late.checks, 1);
}

}  // namespace
}  // namespace swarm::wire
