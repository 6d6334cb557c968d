// Provenance without security (issue 8): a stranger on the run's domain who knows the run id
// (it is in every sample) floods it with samples that try to end the run, stop it, steer robot
// 1 round in circles, fake a robot's readiness and crash the agents with a malformed
// world_state. None of it takes: the run plays all its episodes without a restart, every robot
// reaches its goal as in the in-process twin, and the refused samples are counted. (Not byte
// for byte: a stranger's sample can push a genuine one out of a keep-last reader history, so a
// command may time out and be held; only DDS Security keeps the stranger's samples out.)
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "idl/cyclone_config.hpp"
#include "idl/entities.hpp"
#include "idl/qos_profiles.hpp"
#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kSmall =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_no_obstacles.yaml";

// What the stranger writes: every role's samples, stamped with the run's id.
class Stranger {
 public:
  Stranger(int domain, std::uint64_t run_id)
      : run_id_(run_id),
        participant_(domain, wire::MakeCycloneConfig({.participants = 10})),
        world_state_topic_(wire::WorldStateTopic(participant_)),
        command_topic_(wire::CommandTopic(participant_)),
        run_control_topic_(wire::RunControlTopic(participant_)),
        publisher_(participant_, {}),
        robot_publisher_(participant_, {wire::RobotPartition(1), wire::RobotPartition(2)}),
        subscriber_(participant_, {}),
        world_state_(publisher_, world_state_topic_, wire::WorldStateQos()),
        command_(robot_publisher_, command_topic_, wire::CommandQos()),
        run_control_(publisher_, run_control_topic_, wire::RunControlQos()),
        watch_(subscriber_, world_state_topic_, wire::WorldStateMonitorQos()) {}

  bool Matched() const { return world_state_.Matched() > 0 && command_.Matched() > 0; }

  // One round of attacks.
  void Attack(int bodies) {
    watch_.TakeAll([&](const swarm_wire_WorldState& m) {
      if (m.run_id != run_id_ || m.phase != swarm_wire_kPhaseTick) return;
      // Steer robot 1 at the tick in progress: full speed, hard turn.
      swarm_wire_Command c{1, run_id_, m.episode, m.tick, 0.5, 0.6, -1, 0, 0, 0,
                           0.0, -1, 0.0, 0.0, 0.0, {}, -1};
      command_.Write(c);
    });
    // A fake readiness announcement.
    swarm_wire_Command ready{2,   run_id_, 0,   -1,  0.0, 0.0, -1, 0, 0, 0,
                             0.0, -1,      0.0, 0.0, 0.0, {}, -1};
    command_.Write(ready);
    swarm_wire_RunControl stop{run_id_, swarm_wire_kControlStop, 0, swarm_wire_kModeLockstep};
    run_control_.Write(stop);
    std::vector<swarm_wire_BodyState> body(static_cast<std::size_t>(bodies));
    for (int i = 0; i < bodies; ++i) body[static_cast<std::size_t>(i)].id = static_cast<uint32_t>(i);
    swarm_wire_WorldState end{};
    end.run_id = run_id_;
    end.phase = swarm_wire_kPhaseRunEnd;
    end.bodies = {static_cast<uint32_t>(body.size()), static_cast<uint32_t>(body.size()),
                  body.data(), false};
    world_state_.Write(end);  // well formed enough to be read, but not from the world
    end.bodies._length = 1;   // malformed: one body
    world_state_.Write(end);
  }

 private:
  std::uint64_t run_id_;
  wire::Participant participant_;
  wire::Topic<swarm_wire_WorldState> world_state_topic_;
  wire::Topic<swarm_wire_Command> command_topic_;
  wire::Topic<swarm_wire_RunControl> run_control_topic_;
  wire::Publisher publisher_;
  wire::Publisher robot_publisher_;  // robots 1 and 2's partitions: where the world reads
  wire::Subscriber subscriber_;
  wire::Writer<swarm_wire_WorldState> world_state_;
  wire::Writer<swarm_wire_Command> command_;
  wire::Writer<swarm_wire_RunControl> run_control_;
  wire::Reader<swarm_wire_WorldState> watch_;
};

TEST(SwarmProvenance, AStrangerWhoKnowsTheRunIdCannotEndStopOrSteerIt) {
  const std::string dir = MakeTempDir("provenance");
  // Isolation off: the stranger shares the host's network, as on a real multi-host network.
  const std::string config = dir + "/shared.yaml";
  std::ofstream(config) << ReadFile(kSmall) << "\nruntime:\n  network_isolation: off\n";
  const std::string out = dir + "/dds";
  Process swarm({kSwarm, "run", config, "--out", out, "--progress", "off", "--episodes", "40",
                 "--seed", "3"});
  const auto deadline = std::chrono::steady_clock::now() + seconds(60);
  const RunIds ids = WaitForRunIds(out, seconds(60));
  ASSERT_GE(ids.domain, 0) << "no world log";
  Stranger stranger(ids.domain, ids.run_id);
  while (!stranger.Matched()) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the stranger never matched";
    std::this_thread::sleep_for(milliseconds(10));
  }
  // Attack 20 times a second until the run has played all its episodes (a flood at full speed
  // is another threat: it starves the agents and pushes genuine samples out of keep-last
  // histories, and only DDS Security keeps it out).
  int rounds = 0;
  while (ReadFile(out + "/metrics.json").empty() && std::chrono::steady_clock::now() < deadline) {
    stranger.Attack(4);
    ++rounds;
    std::this_thread::sleep_for(milliseconds(50));
  }
  const ProcessResult r = swarm.Wait(seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(rounds, 10);
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_EQ(m["episodes"], 40);
  EXPECT_EQ(m["agent_restarts"], 0);  // no agent crashed on the malformed samples
  EXPECT_GT(m["dds"]["dropped_samples"].get<int>(), 0);
  // Not steered: every episode ends at the goal, as in process (a robot driven round in
  // circles at full speed would not get there).
  const ProcessResult ref = RunProcess({kSwarm, "run", kSmall, "--out", dir + "/inproc",
                                        "--progress", "off", "--episodes", "40", "--seed", "3",
                                        "--transport", "inproc"},
                                       seconds(60));
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  EXPECT_EQ(ReadJson(dir + "/inproc/metrics.json")["success_rate"], 1.0);
  EXPECT_EQ(m["success_rate"], 1.0);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
