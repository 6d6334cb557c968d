// Who may start and stop a run (idl/provenance.hpp, RunControlWatch): swarm/run_control has one
// instance, and an outsider's samples of it are refused when taken. The processes' readers keep
// 16 of them (idl/qos_profiles.hpp, RunControlReaderQos), so an outsider that writes before a
// process first takes cannot push the orchestrator's START out of the history: with the
// writers' keep-last 1 it could, and the process then waited for START until discovery timed
// out (seen once in SwarmProvenance.AStrangerCannotEndStopOrSteerAShardedRun). Both writers in
// one participant: a local reader gets the samples during the write.
#include <gtest/gtest.h>

#include <filesystem>

#include "idl/cyclone_config.hpp"
#include "idl/domain_claim.hpp"
#include "idl/entities.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "process_runner.hpp"

namespace swarm::wire {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kRunId = 7;
// An outsider's STOPs before the first take: as many as the stranger of the provenance test
// writes in half a second, and fewer than the readers keep.
constexpr int kOutsiderSamples = 10;

swarm_wire_RunControl Control(std::uint8_t command) {
  return {kRunId, command, 0, swarm_wire_kModeLockstep};
}

struct Watched {
  bool started;
  bool stopped;
  std::uint64_t refused;
};

// The orchestrator writes START, then an outsider writes kOutsiderSamples STOPs for the same
// run, and only then does a process with a reader of `reader_qos` take them.
Watched StartThenOutsiderStops(const Qos& reader_qos) {
  const integration::TempDir dir("run_control_watch");
  const fs::path identities = dir.path();
  const DomainClaim claim(-1, 200);
  const Participant participant(claim.DomainId(), MakeCycloneConfig({.participants = 2}));
  const Topic<swarm_wire_RunControl> topic = RunControlTopic(participant);
  const Publisher publisher(participant, {});
  const Subscriber subscriber(participant, {});
  const Writer<swarm_wire_RunControl> orchestrator(publisher, topic, RunControlQos());
  const Writer<swarm_wire_RunControl> outsider(publisher, topic, RunControlQos());
  const Reader<swarm_wire_RunControl> reader(subscriber, topic, reader_qos);
  DeclareIdentity(IdentityFile(identities, "run_control"), orchestrator.get());
  RunControlWatch watch(reader, kRunId, identities);

  orchestrator.Write(Control(swarm_wire_kControlStart));
  for (int i = 0; i < kOutsiderSamples; ++i) outsider.Write(Control(swarm_wire_kControlStop));
  const bool stopped = watch.StopReceived();  // polls: takes what arrived
  return {watch.Started(), stopped, watch.Refused()};
}

TEST(RunControlWatch, AnOutsidersSamplesDoNotPushTheOrchestratorsStartOut) {
  const Watched w = StartThenOutsiderStops(RunControlReaderQos());
  EXPECT_TRUE(w.started) << "START was pushed out of the reader's history";
  EXPECT_FALSE(w.stopped) << "an outsider's STOP was obeyed";
  EXPECT_EQ(w.refused, static_cast<std::uint64_t>(kOutsiderSamples));
}

TEST(RunControlWatch, WithTheWritersDepthOneOutsiderSampleIsEnoughToLoseStart) {
  // The failure the readers' depth prevents: keep-last 1 holds the newest sample only.
  const Watched w = StartThenOutsiderStops(RunControlQos());
  EXPECT_FALSE(w.started);
  EXPECT_FALSE(w.stopped);
  EXPECT_EQ(w.refused, 1u);
}

}  // namespace
}  // namespace swarm::wire
