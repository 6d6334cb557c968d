// The two wake-up primitives the tick runs on (robot_agent/agent_host_node.hpp, "Where a tick
// runs"; world_sim/world_node.hpp, "Waking"): a data listener takes samples on the thread that
// delivers them, until it is removed; a guard condition raised by any thread wakes a waitset and
// stays raised until it is reset.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "idl/cyclone_config.hpp"
#include "idl/domain_claim.hpp"
#include "idl/entities.hpp"
#include "idl/qos_profiles.hpp"

namespace swarm::wire {
namespace {

using std::chrono::milliseconds;

// A reader of run_control and a writer in the same participant: Cyclone delivers locally, on
// the writing thread.
struct LocalTopic {
  explicit LocalTopic(const Participant& p)
      : topic(RunControlTopic(p)),
        publisher(p, {}),
        subscriber(p, {}),
        writer(publisher, topic, RunControlQos()),
        reader(subscriber, topic, RunControlQos()) {}
  Topic<swarm_wire_RunControl> topic;
  Publisher publisher;
  Subscriber subscriber;
  Writer<swarm_wire_RunControl> writer;
  Reader<swarm_wire_RunControl> reader;
};

struct Taken {
  const Reader<swarm_wire_RunControl>* reader{nullptr};
  std::atomic<int> samples{0};
  std::atomic<bool> on_writing_thread{false};
  std::thread::id writing_thread;
};

void TakeOnData(dds_entity_t /*reader*/, void* arg) {
  auto* taken = static_cast<Taken*>(arg);
  taken->samples += taken->reader->TakeAll([](const swarm_wire_RunControl&) {});
  taken->on_writing_thread = std::this_thread::get_id() == taken->writing_thread;
}

swarm_wire_RunControl Start(std::uint64_t run_id) {
  return {run_id, swarm_wire_kControlStart, 0, swarm_wire_kModeLockstep};
}

// Waits (bounded) until `done()`; the bound is far above a delivery on a busy machine.
template <class F>
bool Eventually(F done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(1));
  }
  return done();
}

TEST(DdsWakeup, ADataListenerTakesOnTheDeliveringThreadUntilRemoved) {
  const DomainClaim claim(-1, 200);
  const Participant participant(claim.DomainId(), MakeCycloneConfig({.participants = 2}));
  LocalTopic local(participant);
  Taken taken;
  taken.reader = &local.reader;
  taken.writing_thread = std::this_thread::get_id();
  {
    const DataListener listener(local.reader.get(), &TakeOnData, &taken);
    local.writer.Write(Start(1));
    ASSERT_TRUE(Eventually([&] { return taken.samples == 1; }));
    EXPECT_TRUE(taken.on_writing_thread) << "a local sample is delivered by its writer's thread";
    EXPECT_EQ(local.reader.TakeAll([](const swarm_wire_RunControl&) {}), 0)
        << "the listener took the sample";
  }
  // Removed: the next sample waits in the reader. (50 ms is far longer than the synchronous
  // local delivery above, which completes within the write.)
  local.writer.Write(Start(2));
  std::this_thread::sleep_for(milliseconds(50));
  EXPECT_EQ(taken.samples, 1);
  EXPECT_EQ(local.reader.TakeAll([](const swarm_wire_RunControl&) {}), 1);
}

TEST(DdsWakeup, AGuardConditionWakesAWaitsetAndStaysRaisedUntilReset) {
  const DomainClaim claim(-1, 200);
  const Participant participant(claim.DomainId(), MakeCycloneConfig({.participants = 2}));
  const GuardCondition guard(participant);
  WaitSet waitset(participant);
  waitset.AttachGuard(guard);
  EXPECT_FALSE(waitset.Wait(milliseconds(0)));
  guard.Set();  // raised before anyone waits: not lost
  EXPECT_TRUE(waitset.Wait(milliseconds(0)));
  EXPECT_TRUE(waitset.Wait(milliseconds(0))) << "still raised: a wait does not lower it";
  guard.Reset();
  EXPECT_FALSE(waitset.Wait(milliseconds(10)));
  // Raised from another thread while this one waits: the wait ends then, not at its timeout
  // (20 s; the bound of 10 s leaves a busy machine's scheduling delay plenty of room).
  std::thread raiser([&] {
    std::this_thread::sleep_for(milliseconds(20));
    guard.Set();
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(waitset.Wait(std::chrono::seconds(20)));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  raiser.join();
}

}  // namespace
}  // namespace swarm::wire
