// Who may command which robot (idl/provenance.hpp, TrustedCommandWriters): one swarm/command
// batch per agent process and tick, taken only from the writer that holds its process's role
// (`command_<first robot>`) and only when every robot it names is that process's. Four robots in
// two processes (0-1 and 2-3), both writers in one participant (a local match carries the same
// publication data the world checks).
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "idl/cyclone_config.hpp"
#include "idl/domain_claim.hpp"
#include "idl/entities.hpp"
#include "idl/formation_convert.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/topic_names.hpp"
#include "process_runner.hpp"

namespace swarm::wire {
namespace {

namespace fs = std::filesystem;
using runfiles::DropReason;

RunShape FourRobots() {
  RunShape s;
  s.robots = 4;
  s.bodies = 4;
  s.episodes = 1;
  return s;
}

// The batch keyed `first_robot` naming `robots` (ascending), tick 3 of episode 0.
CommandBatchMessage Batch(int first_robot, const std::vector<int>& robots) {
  CommandBatchMessage batch;
  batch.Begin(first_robot, 1, 0, 3);
  for (int id : robots) {
    core::formation::Command c;
    c.robot_id = id;
    c.tick = 3;
    batch.Add(c);
  }
  return batch;
}

TEST(CommandProvenance, ABatchIsTakenOnlyFromItsProcessAndOnlyForItsRobots) {
  const fs::path identities = integration::MakeTempDir("command_provenance");
  const DomainClaim claim(-1, 200);
  const Participant participant(claim.DomainId(), MakeCycloneConfig({.participants = 2}));
  const Topic<swarm_wire_CommandBatch> topic = CommandTopic(participant);
  const Publisher first(participant, {RobotPartition(0), RobotPartition(1)});
  const Publisher second(participant, {RobotPartition(2), RobotPartition(3)});
  const Subscriber world(participant, RobotPartitions(4));
  const Writer<swarm_wire_CommandBatch> writer0(first, topic, CommandQos());
  const Writer<swarm_wire_CommandBatch> writer2(second, topic, CommandQos());
  const Reader<swarm_wire_CommandBatch> reader(world, topic, CommandQos());
  DeclareIdentity(IdentityFile(identities, ProcessRole("command", 0)), writer0.get());
  DeclareIdentity(IdentityFile(identities, ProcessRole("command", 2)), writer2.get());
  core::config::DeploymentConfig two_per_process;
  two_per_process.robots_per_process = 2;
  TrustedCommandWriters owners(identities,
                               core::config::AgentProcessRanges(4, two_per_process));

  // The checks of the batches `writer` wrote, in order: nullopt (taken) or the refusal.
  const auto verdicts = [&](const Writer<swarm_wire_CommandBatch>& w,
                            const std::vector<CommandBatchMessage>& batches) {
    for (const CommandBatchMessage& b : batches) w.Write(b.msg());
    std::vector<std::optional<Rejection>> out;
    // A local reader gets the samples during the write: they are all there now.
    reader.TakeAllWithInfo([&](const swarm_wire_CommandBatch& m, const dds_sample_info_t& info) {
      Checked<CommandBatch> batch = FromWire(m, FourRobots());
      EXPECT_TRUE(batch.ok());
      out.push_back(owners.Check(reader.get(), batch.value(), info.publication_handle));
    });
    return out;
  };

  const auto from0 = verdicts(writer0, {Batch(0, {0, 1}), Batch(0, {1, 2}), Batch(1, {1})});
  ASSERT_EQ(from0.size(), 3u);
  EXPECT_EQ(from0[0], std::nullopt);  // its own robots: taken
  // Robot 2 is the other process's: the whole batch is refused, robot 1's command with it.
  ASSERT_TRUE(from0[1].has_value());
  EXPECT_EQ(from0[1]->reason, DropReason::kForeign);
  EXPECT_NE(from0[1]->detail.find("names robot 2"), std::string::npos) << from0[1]->detail;
  // No process starts at robot 1.
  ASSERT_TRUE(from0[2].has_value());
  EXPECT_EQ(from0[2]->reason, DropReason::kForeign);
  EXPECT_NE(from0[2]->detail.find("no agent process starts at robot 1"), std::string::npos)
      << from0[2]->detail;

  const auto from2 = verdicts(writer2, {Batch(0, {0}), Batch(2, {2, 3}), Batch(2, {})});
  ASSERT_EQ(from2.size(), 3u);
  // Keyed as the first process but from the second's writer.
  ASSERT_TRUE(from2[0].has_value());
  EXPECT_EQ(from2[0]->reason, DropReason::kForeign);
  EXPECT_NE(from2[0]->detail.find("command_0 identity file"), std::string::npos)
      << from2[0]->detail;
  EXPECT_EQ(from2[1], std::nullopt);
  EXPECT_EQ(from2[2], std::nullopt);  // an empty batch names nobody else's robot

  // A batch below its key's range is another process's too.
  const auto low = verdicts(writer2, {Batch(2, {1, 2})});
  ASSERT_EQ(low.size(), 1u);
  ASSERT_TRUE(low[0].has_value());
  EXPECT_NE(low[0]->detail.find("names robot 1"), std::string::npos) << low[0]->detail;
  if (!HasFailure()) fs::remove_all(identities);
}

}  // namespace
}  // namespace swarm::wire
