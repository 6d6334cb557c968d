#include "idl/tick_barrier.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "idl/qos_profiles.hpp"

namespace swarm::wire {
namespace {

using std::chrono::milliseconds;
using Duration = TickBarrier::Duration;
using TimePoint = TickBarrier::TimePoint;

// A node on a made-up clock: samples arrive at given times; Block() moves the clock to the end
// of the wait or to the next arrival, whichever is first (as a waitset wakes on a sample).
struct FakeNode {
  explicit FakeNode(std::vector<milliseconds> arrivals_ms) : arrivals(std::move(arrivals_ms)) {}
  bool Collect() {
    ++collects;
    int in = 0;
    for (milliseconds a : arrivals) in += now >= start + a ? 1 : 0;
    return in == static_cast<int>(arrivals.size());
  }
  void Resend() { resent_at.push_back(now - start); }
  void Block(Duration d) {
    EXPECT_GT(d, Duration::zero());
    blocks.push_back(d);
    TimePoint wake = now + d;
    for (milliseconds a : arrivals) {
      if (start + a > now && start + a < wake) wake = start + a;
    }
    now = wake;
  }
  TimePoint Now() const { return now; }

  TimePoint start{TimePoint{} + std::chrono::seconds(10)};
  TimePoint now{start};
  std::vector<milliseconds> arrivals;  // after start
  std::vector<Duration> resent_at;     // after start
  std::vector<Duration> blocks;
  int collects{0};
};

TEST(TickBarrier, SamplesAlreadyInEndTheWaitWithoutBlocking) {
  TickBarrier barrier;
  FakeNode node({milliseconds(0), milliseconds(0)});
  EXPECT_EQ(barrier.Await(node, node.start + milliseconds(500)), TickEnd::kComplete);
  EXPECT_TRUE(node.blocks.empty());
  EXPECT_EQ(node.collects, 1);
}

TEST(TickBarrier, EndsAtTheLastSampleWithNoResendBeforeTheInterval) {
  TickBarrier barrier;
  FakeNode node({milliseconds(3), milliseconds(30)});
  EXPECT_EQ(barrier.Await(node, node.start + milliseconds(500)), TickEnd::kComplete);
  EXPECT_EQ(node.now, node.start + milliseconds(30));
  EXPECT_TRUE(node.resent_at.empty());
  EXPECT_EQ(barrier.Resends(), 0u);
}

TEST(TickBarrier, ResendsEveryIntervalOfSilenceUntilTheLastSample) {
  TickBarrier barrier;
  FakeNode node({milliseconds(10), milliseconds(175)});
  EXPECT_EQ(barrier.Await(node, node.start + milliseconds(500)), TickEnd::kComplete);
  // kResendAfter = 50 ms: resends at 50, 100, 150 ms, then the sample at 175 ms ends it.
  const std::vector<Duration> expected = {kResendAfter, 2 * kResendAfter, 3 * kResendAfter};
  EXPECT_EQ(node.resent_at, expected);
  EXPECT_EQ(barrier.Resends(), 3u);
}

TEST(TickBarrier, GivesUpAtTheDeadlineWithoutBlockingPastIt) {
  TickBarrier barrier;
  FakeNode node({milliseconds(5), milliseconds(900)});
  EXPECT_EQ(barrier.Await(node, node.start + milliseconds(120)), TickEnd::kDeadline);
  EXPECT_EQ(node.now, node.start + milliseconds(120));
  EXPECT_EQ(node.resent_at.size(), 2u);  // at 50 and 100 ms
}

TEST(TickBarrier, ADeadlineAlreadyPastCollectsOnceAndWaitsForNothing) {
  TickBarrier barrier;
  FakeNode node({milliseconds(1)});
  EXPECT_EQ(barrier.Await(node, node.start - milliseconds(1)), TickEnd::kDeadline);
  EXPECT_EQ(node.collects, 1);
  EXPECT_TRUE(node.blocks.empty());
}

TEST(TickBarrier, WithoutADeadlineItWaitsAsLongAsItTakes) {
  TickBarrier barrier;
  FakeNode node({milliseconds(2000)});
  EXPECT_EQ(barrier.Await(node, TickBarrier::kNoDeadline), TickEnd::kComplete);
  EXPECT_EQ(node.now, node.start + milliseconds(2000));
  EXPECT_EQ(barrier.Resends(), 39u);  // at 50, 100, ... 1950 ms; the sample at 2000 ms ends it
}

TEST(TickBarrier, SlowTicksStretchTheResendInterval) {
  TickBarrier barrier;
  barrier.Observe(milliseconds(80));  // a large swarm's typical tick (resend_clock.hpp)
  EXPECT_EQ(barrier.ResendInterval(), milliseconds(160));
  FakeNode node({milliseconds(300)});
  EXPECT_EQ(barrier.Await(node, node.start + milliseconds(500)), TickEnd::kComplete);
  const std::vector<Duration> expected = {milliseconds(160)};
  EXPECT_EQ(node.resent_at, expected);
}

// The split form (Begin / ResendIfDue) keeps the same clock as Await: the first resend an
// interval after Begin, then one per interval, whenever the clock-keeping thread looks.
TEST(TickBarrier, TheSplitFormResendsOnAwaitsClock) {
  TickBarrier barrier;
  FakeNode node({});
  barrier.Begin(node.start);
  EXPECT_EQ(barrier.ResendIfDue(node, node.start + milliseconds(10)), node.start + kResendAfter);
  EXPECT_TRUE(node.resent_at.empty());
  node.now = node.start + kResendAfter + milliseconds(5);  // the thread woke 5 ms late
  EXPECT_EQ(barrier.ResendIfDue(node, node.now), node.now + kResendAfter);
  EXPECT_EQ(node.resent_at.size(), 1u);
  // A new wait restarts the clock: nothing is due an instant after it.
  barrier.Begin(node.now);
  EXPECT_EQ(barrier.ResendIfDue(node, node.now), node.now + kResendAfter);
  EXPECT_EQ(barrier.Resends(), 1u);
}

}  // namespace
}  // namespace swarm::wire
