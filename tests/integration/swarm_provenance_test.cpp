// Provenance without security (issue 8): a stranger on the run's domain who knows the run id
// (it is in every sample) floods it with samples that try to end the run, stop it, steer robot
// 1 round in circles, fake a robot's readiness and crash the agents with a malformed
// world_state. None of it takes: the run plays all its episodes without a restart, every robot
// reaches its goal as in the in-process twin, and the refused samples are counted. (Not byte
// for byte: a stranger's sample can push a genuine one out of a keep-last reader history, so a
// command may time out and be held; only DDS Security keeps the stranger's samples out.)
// Both with one agent process per robot and with two robots per process, where each process
// reads its world_state shard in a partition of its own (core/formation/world_shard.hpp) and
// the stranger writes there too.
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
#include "idl/formation_convert.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/topic_names.hpp"
#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kSmall =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_no_obstacles.yaml";

// What the stranger writes: every role's samples, stamped with the run's id; world_state also
// in the shard partitions of processes starting at robots 0 and 2.
class Stranger {
 public:
  Stranger(int domain, std::uint64_t run_id)
      : run_id_(run_id),
        participant_(domain, wire::MakeCycloneConfig({.participants = 10})),
        world_state_topic_(wire::WorldStateTopic(participant_)),
        command_topic_(wire::CommandTopic(participant_)),
        run_control_topic_(wire::RunControlTopic(participant_)),
        publisher_(participant_, {}),
        shard_publisher_(participant_,
                         {wire::WorldShardPartition(0), wire::WorldShardPartition(2)}),
        robot_publisher_(participant_, {wire::RobotPartition(1), wire::RobotPartition(2)}),
        subscriber_(participant_, {}),
        world_state_(publisher_, world_state_topic_, wire::WorldStateQos()),
        shard_world_state_(shard_publisher_, world_state_topic_, wire::WorldStateQos()),
        command_(robot_publisher_, command_topic_, wire::CommandQos()),
        run_control_(publisher_, run_control_topic_, wire::RunControlQos()),
        watch_(subscriber_, world_state_topic_, wire::WorldStateMonitorQos()) {}

  // Matched by the world's command reader and, `sharded`, by an agent process's shard reader
  // (else by the agents' whole-snapshot readers).
  bool Matched(bool sharded) const {
    const auto& world_state = sharded ? shard_world_state_ : world_state_;
    return world_state.Matched() > 0 && command_.Matched() > 0;
  }

  // One round of attacks.
  void Attack(int bodies) {
    watch_.TakeAll([&](const swarm_wire_WorldState& m) {
      if (m.run_id != run_id_ || m.phase != swarm_wire_kPhaseTick) return;
      // Steer robot 1 at the tick in progress: full speed, hard turn, in a batch keyed as the
      // process of robot 1 alone and in one keyed as the process of robots 0 and 1.
      core::formation::Command c;
      c.robot_id = 1;
      c.speed_mps = 0.5;
      c.heading_change_rad = 0.6;
      for (int first : {1, 0}) {
        batch_.Begin(first, run_id_, m.episode, m.tick);
        batch_.Add(c);
        command_.Write(batch_.msg());
      }
    });
    // A fake readiness announcement.
    core::formation::Command ready;
    ready.robot_id = 2;
    ready.tick = -1;
    batch_.Begin(2, run_id_, 0, -1);
    batch_.Add(ready);
    command_.Write(batch_.msg());
    swarm_wire_RunControl stop{run_id_, swarm_wire_kControlStop, 0, swarm_wire_kModeLockstep};
    run_control_.Write(stop);
    std::vector<swarm_wire_BodyState> body(static_cast<std::size_t>(bodies));
    for (int i = 0; i < bodies; ++i) body[static_cast<std::size_t>(i)].id = static_cast<uint32_t>(i);
    swarm_wire_WorldState end{};
    end.run_id = run_id_;
    end.phase = swarm_wire_kPhaseRunEnd;
    end.bodies = {static_cast<uint32_t>(body.size()), static_cast<uint32_t>(body.size()),
                  body.data(), false};
    for (const auto* w : {&world_state_, &shard_world_state_}) {
      end.bodies._length = static_cast<uint32_t>(body.size());
      w->Write(end);  // well formed enough to be read, but not from the world
      end.bodies._length = 1;  // malformed: one body
      w->Write(end);
    }
  }

 private:
  std::uint64_t run_id_;
  wire::Participant participant_;
  wire::Topic<swarm_wire_WorldState> world_state_topic_;
  wire::Topic<swarm_wire_CommandBatch> command_topic_;
  wire::Topic<swarm_wire_RunControl> run_control_topic_;
  wire::Publisher publisher_;
  wire::Publisher shard_publisher_;  // where sharded agent processes read world_state
  wire::Publisher robot_publisher_;  // robots 1 and 2's partitions: where the world reads
  wire::Subscriber subscriber_;
  wire::Writer<swarm_wire_WorldState> world_state_;
  wire::Writer<swarm_wire_WorldState> shard_world_state_;
  wire::Writer<swarm_wire_CommandBatch> command_;
  wire::Writer<swarm_wire_RunControl> run_control_;
  wire::Reader<swarm_wire_WorldState> watch_;
  wire::CommandBatchMessage batch_;
};

// Episodes of the attacked run: long enough for the attack's rounds (at least 10, checked
// below) whatever the transport's speed. 40 once sufficed; with one command sample per agent
// process the K = 2 run played them in 9 rounds (0.45 s) on a quiet machine. 110, because with
// seed 3 episodes 0-110 all end at the goal in process and episode 111 does not (two robots of
// the obstacle-free formation touch), and "not steered" below asks every episode to succeed.
constexpr int kEpisodes = 110;

// The attacked run of formation_no_obstacles with `robots_per_process` robots per agent process
// (2: sharded world_state), against its in-process twin.
void PlayAttacked(int robots_per_process) {
  const std::string dir = MakeTempDir("provenance");
  // Isolation off: the stranger shares the host's network, as on a real multi-host network.
  const std::string config = dir + "/shared.yaml";
  std::ofstream(config) << ReadFile(kSmall) << "\nruntime:\n  network_isolation: off\n"
                        << "deployment:\n  robots_per_process: " << robots_per_process << "\n";
  const std::string out = dir + "/dds";
  Process swarm({kSwarm, "run", config, "--out", out, "--progress", "off", "--episodes",
                 std::to_string(kEpisodes), "--seed", "3"});
  const auto deadline = std::chrono::steady_clock::now() + seconds(60);
  const RunIds ids = WaitForRunIds(out, seconds(60));
  ASSERT_GE(ids.domain, 0) << "no world log";
  Stranger stranger(ids.domain, ids.run_id);
  while (!stranger.Matched(robots_per_process > 1)) {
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
  EXPECT_EQ(m["episodes"], kEpisodes);
  EXPECT_EQ(m["agent_restarts"], 0);  // no agent crashed on the malformed samples
  // The world refused the stranger's command batches, the agents its world_state (and said so
  // in their batches): all foreign or malformed.
  EXPECT_GT(m["dds"]["dropped_by_reason"]["foreign"].get<int>(), 0);
  EXPECT_GT(m["dds"]["dropped_by_reason"]["shape"].get<int>(), 0);
  // Not steered: every episode ends at the goal, as in process (a robot driven round in
  // circles at full speed would not get there).
  const ProcessResult ref = RunProcess({kSwarm, "run", kSmall, "--out", dir + "/inproc",
                                        "--progress", "off", "--episodes",
                                        std::to_string(kEpisodes), "--seed", "3",
                                        "--transport", "inproc"},
                                       seconds(60));
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  EXPECT_EQ(ReadJson(dir + "/inproc/metrics.json")["success_rate"], 1.0);
  EXPECT_EQ(m["success_rate"], 1.0);
  if (!testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(SwarmProvenance, AStrangerWhoKnowsTheRunIdCannotEndStopOrSteerIt) { PlayAttacked(1); }

TEST(SwarmProvenance, AStrangerCannotEndStopOrSteerAShardedRun) { PlayAttacked(2); }

}  // namespace
}  // namespace swarm::integration
