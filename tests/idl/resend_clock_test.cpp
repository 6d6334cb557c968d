#include "idl/resend_clock.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace swarm::wire {
namespace {

using std::chrono::milliseconds;

TEST(ResendClock, StartsAtTheLossRepairInterval) {
  const ResendClock clock;
  EXPECT_EQ(clock.Interval(), kResendAfter);
}

TEST(ResendClock, FastTicksKeepTheLossRepairInterval) {
  ResendClock clock;
  for (int i = 0; i < 20; ++i) clock.Observe(milliseconds(2));
  EXPECT_EQ(clock.Interval(), kResendAfter);
}

TEST(ResendClock, SlowTicksStretchItToTwiceTheTypicalTick) {
  ResendClock clock;
  clock.Observe(milliseconds(80));  // the first tick sets the average
  EXPECT_EQ(clock.Interval(), milliseconds(160));
  clock.Observe(milliseconds(160));  // 80 + (160 - 80) / 8 = 90
  EXPECT_EQ(clock.Interval(), milliseconds(180));
}

TEST(ResendClock, OneLongTickMovesTheAverageByAnEighth) {
  ResendClock clock;
  clock.Observe(milliseconds(40));
  clock.Observe(milliseconds(840));  // 40 + 800 / 8 = 140
  EXPECT_EQ(clock.Interval(), milliseconds(280));
}

}  // namespace
}  // namespace swarm::wire
