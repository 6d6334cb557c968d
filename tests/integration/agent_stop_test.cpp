// STOP ends an agent process at any point of a tick (robot_agent/agent_host_node.hpp): one
// swarm-agent process (robot 0 of formation_opposite, bnl-ids, sync learning) in a run whose
// every other part is this test's participant: the orchestrator (run_control), the world
// (world_state, the command reader), the learner (policy) and robots 1-3 (agent_state endpoints
// that match and never write, as agents that left on STOP before answering the tick).
// In sync learning an episode's tick 0 waits up to learning.sync_timeout_s (60 s here) for the
// episode's model and for the neighbours' states; a process that kept waiting after STOP
// outlived the orchestrator's grace. That hung SwarmResume's terminated DDS run when STOP
// reached some agents before world_state(tick 0) and the others just after it.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/formation/learning_setup.hpp"
#include "core/learning/q_learner.hpp"
#include "idl/cyclone_config.hpp"
#include "idl/domain_claim.hpp"
#include "idl/entities.hpp"
#include "idl/files/config_loader.hpp"
#include "idl/formation_convert.hpp"
#include "idl/learning_convert.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/run_shape.hpp"
#include "idl/topic_names.hpp"
#include "process_runner.hpp"
#include "swarm_command.hpp"
#include "world_sim/world.hpp"

namespace swarm::integration {
namespace {

namespace cf = core::formation;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr std::uint64_t kRunId = 77;
constexpr int kNeighbours = 3;  // robots 1-3: robot 0's in- and out-neighbours (complete graph)

// formation_opposite with the small learner of swarm_resume_test.cpp: sync mode, tick 0 of an
// episode waits up to 60 s.
fs::path StopConfig(const fs::path& dir) {
  std::string text = ReadFile(std::string(BNL_SOURCE_DIR) +
                              "/configs/scenarios/formation_opposite.yaml");
  const std::string from = "policy: consensus";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, from.size(), "policy: bnl-ids");
  text += "learning:\n  hidden_sizes: [32, 32]\n  batch_size: 32\n  learning_starts: 50\n"
          "  replay_capacity: 5000\n  refit_samples: 2000\n  sync_timeout_s: 60\n";
  const fs::path path = dir / "stop.yaml";
  std::ofstream(path) << text;
  return path;
}

// The rest of the run around agent process 0, on one participant; every writer holds the role
// the agent trusts (idl/provenance.hpp).
class RunAroundAgent {
 public:
  RunAroundAgent(int domain, const fs::path& identities, const core::config::RunConfig& config)
      : config_(config),
        participant_(domain, wire::MakeCycloneConfig({.participants = 2})),
        run_control_topic_(wire::RunControlTopic(participant_)),
        world_state_topic_(wire::WorldStateTopic(participant_)),
        command_topic_(wire::CommandTopic(participant_)),
        policy_topic_(wire::PolicyTopic(participant_)),
        agent_state_topic_(wire::AgentStateTopic(participant_)),
        publisher_(participant_, {}),
        robot0_subscriber_(participant_, {wire::RobotPartition(0)}),
        run_control_(publisher_, run_control_topic_, wire::RunControlQos()),
        world_state_(publisher_, world_state_topic_, wire::WorldStateQos()),
        policy_(publisher_, policy_topic_, wire::PolicyQos()),
        commands_(robot0_subscriber_, command_topic_, wire::CommandQos()) {
    wire::DeclareIdentity(wire::IdentityFile(identities, "run_control"), run_control_.get());
    wire::DeclareIdentity(wire::IdentityFile(identities, "world_state"), world_state_.get());
    wire::DeclareIdentity(wire::IdentityFile(identities, std::string(wire::kPolicyRole)),
                          policy_.get());
    for (int robot = 1; robot <= kNeighbours; ++robot) {
      neighbour_publishers_.push_back(
          std::make_unique<wire::Publisher>(participant_,
                                            std::vector{wire::RobotPartition(robot)}));
      neighbour_states_.push_back(std::make_unique<wire::Writer<swarm_wire_AgentState>>(
          *neighbour_publishers_.back(), agent_state_topic_, wire::AgentStateQos()));
      robot0_states_.push_back(std::make_unique<wire::Reader<swarm_wire_AgentState>>(
          robot0_subscriber_, agent_state_topic_, wire::AgentStateQos()));
    }
  }

  std::string CycloneXml() const { return wire::MakeCycloneConfig({.participants = 2}); }

  void Control(std::uint8_t command) const {
    swarm_wire_RunControl m{};
    m.run_id = kRunId;
    m.command = command;
    m.episode_budget = 1;
    m.mode = swarm_wire_kModeLockstep;
    run_control_.Write(m);
  }

  // Model version 0, as the learner publishes it first.
  void PublishModel() const {
    const cf::ObservationConfig observation = cf::MakeObservationConfig(config_.learning);
    core::math::Rng init(5);
    const core::learning::QLearner learner(
        cf::ObservationSize(observation), wire::MakeRunShape(config_).num_actions,
        cf::MakeQLearnerConfig(config_.run.policy, config_.learning), init);
    wire::PolicyMessage message;
    message.Fill(learner.Latest(), 0, kRunId);
    policy_.Write(message.msg());
  }

  // world_state(episode 0, tick 0); true once the agent process has it.
  bool WriteTickZero() const {
    world_sim::World world(config_.scenario, config_.run.seed, kRunId);
    wire::WorldStateMessage message;
    message.Fill(world.Snapshot(), swarm_wire_kPhaseTick);
    world_state_.Write(message.msg());
    return world_state_.WaitForAcks(seconds(30));
  }

  // Until the agent announced its robot (the tick -1 batch) or `timeout` passed.
  bool AwaitAnnouncement(Clock::duration timeout) const {
    return Await(timeout, [&] {
      bool announced = false;
      commands_.TakeAll([&](const swarm_wire_CommandBatch& m) {
        announced |= m.run_id == kRunId && m.tick == -1;
      });
      return announced;
    });
  }

  // Until robot 0's agent_state of (episode 0, tick 0) reached every neighbour, or `timeout`.
  bool AwaitOwnStateOfTickZero(Clock::duration timeout) const {
    std::vector<bool> got(robot0_states_.size(), false);
    return Await(timeout, [&] {
      for (std::size_t i = 0; i < robot0_states_.size(); ++i) {
        robot0_states_[i]->TakeAll([&](const swarm_wire_AgentState& m) {
          got[i] = got[i] || (m.run_id == kRunId && m.robot_id == 0 && m.episode == 0 &&
                              m.tick == 0);
        });
      }
      return std::all_of(got.begin(), got.end(), [](bool g) { return g; });
    });
  }

 private:
  template <typename F>
  static bool Await(Clock::duration timeout, F&& done) {
    const auto deadline = Clock::now() + timeout;
    while (!done()) {
      if (Clock::now() >= deadline) return false;
      std::this_thread::sleep_for(milliseconds(10));
    }
    return true;
  }

  const core::config::RunConfig& config_;
  wire::Participant participant_;
  wire::Topic<swarm_wire_RunControl> run_control_topic_;
  wire::Topic<swarm_wire_WorldState> world_state_topic_;
  wire::Topic<swarm_wire_CommandBatch> command_topic_;
  wire::Topic<swarm_wire_Policy> policy_topic_;
  wire::Topic<swarm_wire_AgentState> agent_state_topic_;
  wire::Publisher publisher_;
  wire::Subscriber robot0_subscriber_;
  wire::Writer<swarm_wire_RunControl> run_control_;
  wire::Writer<swarm_wire_WorldState> world_state_;
  wire::Writer<swarm_wire_Policy> policy_;
  wire::Reader<swarm_wire_CommandBatch> commands_;
  std::vector<std::unique_ptr<wire::Publisher>> neighbour_publishers_;
  std::vector<std::unique_ptr<wire::Writer<swarm_wire_AgentState>>> neighbour_states_;
  std::vector<std::unique_ptr<wire::Reader<swarm_wire_AgentState>>> robot0_states_;
};

// Where the agent is when STOP comes.
enum class StopPoint {
  kGatheringTickZero,  // it answered tick 0 and waits for robots 1-3's states
  kAwaitingTheModel,   // tick 0 came, no model: it waits for the episode's model
};

// Starts agent process 0, brings it to `point`, sends STOP and expects it to end at once, well.
void ExpectStopEndsTheAgent(StopPoint point) {
  const TempDir dir("agent-stop");
  const fs::path identities = fs::path(dir.path()) / "identities";
  fs::create_directories(identities);
  const fs::path config_path = StopConfig(dir.path());
  const core::config::RunConfig config = runfiles::LoadRunConfig(config_path);
  const wire::DomainClaim claim(-1, 200);
  const RunAroundAgent run(claim.DomainId(), identities, config);
  run.Control(swarm_wire_kControlStart);
  if (point == StopPoint::kGatheringTickZero) run.PublishModel();
  Process agent({"/usr/bin/env", "CYCLONEDDS_URI=" + run.CycloneXml(), kBin + "swarm-agent",
                 "--config", config_path.string(), "--domain", std::to_string(claim.DomainId()),
                 "--run-id", std::to_string(kRunId), "--identities", identities.string(),
                 "--robot-id", "0"});
  // Discovery takes well under a second here; 60 s rides out a loaded machine.
  ASSERT_TRUE(run.AwaitAnnouncement(seconds(60))) << agent.Wait(seconds(1)).output;
  ASSERT_TRUE(run.WriteTickZero()) << agent.Wait(seconds(1)).output;
  if (point == StopPoint::kGatheringTickZero) {
    ASSERT_TRUE(run.AwaitOwnStateOfTickZero(seconds(30))) << agent.Wait(seconds(1)).output;
  } else {
    // The agent has the sample (acknowledged); its loop is in the model wait within
    // milliseconds. (Were it slower, STOP would find it between ticks and the test would pass
    // without testing the model wait: it cannot fail for the wrong reason.)
    std::this_thread::sleep_for(milliseconds(500));
  }
  run.Control(swarm_wire_kControlStop);
  // The agent leaves at once, then drains its experience (at most 2 s) and waits for the acks
  // (at most 2 s); 20 s tolerates a loaded machine and is a third of the 60 s wait that used to
  // outlast STOP.
  const ProcessResult r = agent.Wait(seconds(20));
  ASSERT_NE(r.exit_code, -1000) << "swarm-agent still running 20 s after STOP, "
                                << (point == StopPoint::kGatheringTickZero
                                        ? "gathering tick 0's neighbour states"
                                        : "waiting for episode 0's model")
                                << " (killed by the test):\n"
                                << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(AgentStop, StopEndsTheWaitForNeighbourStatesAtTickZero) {
  ExpectStopEndsTheAgent(StopPoint::kGatheringTickZero);
}

TEST(AgentStop, StopEndsTheWaitForTheEpisodesModel) {
  ExpectStopEndsTheAgent(StopPoint::kAwaitingTheModel);
}

}  // namespace
}  // namespace swarm::integration
