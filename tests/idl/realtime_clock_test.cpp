#include "idl/realtime_clock.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>

namespace swarm::wire {
namespace {

using std::chrono::milliseconds;
using TimePoint = RealtimeClock::TimePoint;

// Made-up times: ms after an arbitrary origin (no clock is read, nothing sleeps).
TimePoint At(int ms) { return TimePoint{} + milliseconds(1000 + ms); }

TEST(RealtimeClock, RefusesAPeriodThatIsNotPositive) {
  EXPECT_THROW(RealtimeClock(milliseconds(0)), std::invalid_argument);
  EXPECT_THROW(RealtimeClock(milliseconds(-5)), std::invalid_argument);
}

TEST(RealtimeClock, TicksOnTimeKeepTheirSlotsOnePeriodApart) {
  RealtimeClock clock(milliseconds(20));
  EXPECT_EQ(clock.StartTick(At(0)), At(20));
  // Published 1 ms after its slot (the step's time): the phase holds, the rate stays exact.
  EXPECT_EQ(clock.StartTick(At(21)), At(40));
  EXPECT_EQ(clock.StartTick(At(40)), At(60));
  EXPECT_EQ(clock.StartTick(At(69)), At(80));  // 9 ms late (< half a period): still in phase
  EXPECT_EQ(clock.Deadline(), At(80));
  EXPECT_EQ(clock.Overruns(), 0u);
}

TEST(RealtimeClock, AnOverrunRestartsTheScheduleWithAWholePeriod) {
  RealtimeClock clock(milliseconds(20));
  clock.StartTick(At(0));
  // Tick 0 waited 500 ms (a model wait, a stall): its slot was 20 ms, now is 520 ms. Before
  // issue 21 the next deadline was 40 ms, already 480 ms in the past.
  EXPECT_EQ(clock.StartTick(At(520)), At(540));
  EXPECT_EQ(clock.Overruns(), 1u);
  // The ticks after it keep the new phase: no missed slot is caught up.
  EXPECT_EQ(clock.StartTick(At(541)), At(560));
  EXPECT_EQ(clock.StartTick(At(560)), At(580));
  EXPECT_EQ(clock.Overruns(), 1u);
}

TEST(RealtimeClock, EveryTickGetsMoreThanHalfAPeriodToCollectCommands) {
  RealtimeClock clock(milliseconds(20));
  TimePoint slot = clock.StartTick(At(0));
  for (int lateness_ms = 0; lateness_ms <= 60; ++lateness_ms) {
    const TimePoint start = slot + milliseconds(lateness_ms);
    slot = clock.StartTick(start);
    EXPECT_GT(slot - start, milliseconds(10)) << lateness_ms << " ms late";
    EXPECT_LE(slot - start, milliseconds(20)) << lateness_ms << " ms late";
  }
  // Late by 10 ms (half a period) or more: an overrun; 0-9 ms: in phase.
  EXPECT_EQ(clock.Overruns(), 51u);
}

TEST(RealtimeClock, ExactlyHalfAPeriodLateIsAnOverrun) {
  RealtimeClock clock(milliseconds(20));
  clock.StartTick(At(0));
  EXPECT_EQ(clock.StartTick(At(30)), At(50));
  EXPECT_EQ(clock.Overruns(), 1u);
}

}  // namespace
}  // namespace swarm::wire
