#include "world_sim/command_deadline.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace swarm::world_sim {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using TimePoint = std::chrono::steady_clock::time_point;

const TimePoint kPublished = TimePoint{} + seconds(100);
const TimePoint kSlot = kPublished + milliseconds(20);  // a realtime tick at 50 Hz

CommandWaits Waits(bool realtime, bool sync_learning) {
  CommandWaits w;
  w.command_timeout = milliseconds(500);
  w.model_timeout = seconds(60);
  w.discovery_timeout = seconds(120);
  w.realtime = realtime;
  w.sync_learning = sync_learning;
  return w;
}

TEST(CommandDeadline, LockstepWaitsTheCommandTimeout) {
  EXPECT_EQ(CommandDeadline(Waits(false, false), kPublished, kSlot, 7, false),
            kPublished + milliseconds(500));
  EXPECT_EQ(CommandDeadline(Waits(false, false), kPublished, kSlot, 0, false),
            kPublished + milliseconds(500));
}

TEST(CommandDeadline, RealtimeWaitsUntilTheNextSlot) {
  EXPECT_EQ(CommandDeadline(Waits(true, false), kPublished, kSlot, 7, false), kSlot);
  EXPECT_EQ(CommandDeadline(Waits(true, true), kPublished, kSlot, 7, false), kSlot);
}

// world_node.hpp: the tick-0 model wait of sync learning holds in realtime mode too (before
// issue 21 realtime ignored it, and tick 0's commands came after the slot and were held).
TEST(CommandDeadline, TickZeroOfSyncLearningWaitsForTheModelInBothModes) {
  EXPECT_EQ(CommandDeadline(Waits(false, true), kPublished, kSlot, 0, false),
            kPublished + seconds(60));
  EXPECT_EQ(CommandDeadline(Waits(true, true), kPublished, kSlot, 0, false),
            kPublished + seconds(60));
}

TEST(CommandDeadline, ARecoveredWorldsFirstTickWaitsForDiscovery) {
  for (bool realtime : {false, true}) {
    for (bool sync : {false, true}) {
      EXPECT_EQ(CommandDeadline(Waits(realtime, sync), kPublished, kSlot, 0, true),
                kPublished + seconds(120));
    }
  }
}

}  // namespace
}  // namespace swarm::world_sim
