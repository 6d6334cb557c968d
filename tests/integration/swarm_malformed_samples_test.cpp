// The validating edge over loopback DDS (issue 21): a participant on the run's domain, who
// knows the run id, writes every malformed kind of the table into a short sync learning
// run, once each, in its second episode:
// - experience with the wrong observation length, mixed lengths, action 999, episode 2^31-1,
//   and a well-formed batch that is not from robot 0's agent;
// - policy with a zero and a negative Cholesky diagonal, a prior of -1, NaN phi_y, NaN weights,
//   and a well-formed model with version 4294967295;
// - agent_state with NaN, and a well-formed one 1000 m away, for the tick in progress.
// The run exits 0 with no process restarted, plays exactly its undisturbed twin (sync learning
// over DDS equals the in-process run byte for byte, tests/integration/swarm_learning_test.cpp),
// and metrics.json counts every drop under its reason.
// With --secure, an insider holding agent 1's real identity and permissions (a compromised agent
// process) writes what those permit: a NaN agent_state in robot 1's partition and an experience
// batch with action 999; both are dropped and counted as without security.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "core/formation/learning_setup.hpp"
#include "core/learning/q_learner.hpp"
#include "idl/cyclone_config.hpp"
#include "idl/entities.hpp"
#include "idl/files/config_loader.hpp"
#include "idl/formation_convert.hpp"
#include "idl/learning_convert.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/run_shape.hpp"
#include "process_runner.hpp"
#include "run_equality.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace cf = core::formation;
namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kOpposite =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_opposite.yaml";
constexpr int kEpisodes = 20;
constexpr int kAgentProcesses = 4;  // formation_opposite: 4 robots, one per process

// formation_opposite with the small, fast learner of swarm_learning_test.cpp, on the host's
// network (isolation off) so that the test's participant can join the run's domain.
std::string LearningConfig(const std::string& dir) {
  std::string text = ReadFile(kOpposite);
  const std::string from = "policy: consensus";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, from.size(), "policy: bnl-ids");
  const std::string runtime = "\nruntime:\n";
  const std::size_t runtime_at = text.find(runtime);
  EXPECT_NE(runtime_at, std::string::npos);
  text.insert(runtime_at + runtime.size(), "  network_isolation: off\n");
  text +=
      "learning:\n  hidden_sizes: [32, 32]\n  batch_size: 32\n  learning_starts: 50\n"
      "  replay_capacity: 5000\n  refit_samples: 2000\n  publish_every_episodes: 1\n"
      "  checkpoint_every_episodes: 2\n  sync_timeout_s: 60\n";
  const std::string path = dir + "/learn.yaml";
  std::ofstream(path) << text;
  return path;
}

// A participant in the run who holds no role: it writes each malformed kind once.
class Insider {
 public:
  Insider(int domain, std::uint64_t run_id, const core::config::RunConfig& config)
      : run_id_(run_id),
        config_(config),
        shape_(wire::MakeRunShape(config)),
        participant_(domain, wire::MakeCycloneConfig({.participants = 10})),
        experience_topic_(wire::ExperienceTopic(participant_)),
        policy_topic_(wire::PolicyTopic(participant_)),
        agent_state_topic_(wire::AgentStateTopic(participant_)),
        world_state_topic_(wire::WorldStateTopic(participant_)),
        publisher_(participant_, {}),
        robot0_publisher_(participant_, {wire::RobotPartition(0)}),
        robot1_publisher_(participant_, {wire::RobotPartition(1)}),
        subscriber_(participant_, {}),
        experience_(publisher_, experience_topic_, wire::ExperienceQos()),
        // Deep enough that the six models written back to back all reach every agent.
        policy_(publisher_, policy_topic_, wire::PolicyReaderQos()),
        robot0_state_(robot0_publisher_, agent_state_topic_, wire::AgentStateQos()),
        robot1_state_(robot1_publisher_, agent_state_topic_, wire::AgentStateQos()),
        watch_(subscriber_, world_state_topic_, wire::WorldStateMonitorQos()) {}

  // The learner reads its experience, every agent process its models, robots 1-3 robot 0's and
  // robots 0, 2, 3 robot 1's agent_state (complete graph).
  bool Matched() const {
    return experience_.Matched() >= 1 && policy_.Matched() >= kAgentProcesses &&
           robot0_state_.Matched() >= 3 && robot1_state_.Matched() >= 3;
  }
  std::string MatchReport() const {
    return "experience readers " + std::to_string(experience_.Matched()) + "/1, policy readers " +
           std::to_string(policy_.Matched()) + "/" + std::to_string(kAgentProcesses) +
           ", agent_state readers " + std::to_string(robot0_state_.Matched()) + "/3 and " +
           std::to_string(robot1_state_.Matched()) + "/3";
  }

  // The newest tick sample of the run's world (episode, tick), or {-1, -1}.
  std::pair<int, int> Tick() {
    watch_.TakeAll([&](const swarm_wire_WorldState& m) {
      if (m.run_id == run_id_ && m.phase == swarm_wire_kPhaseTick) tick_ = {m.episode, m.tick};
    });
    return tick_;
  }

  void WriteMalformedExperience(int episode) {
    const int obs = shape_.observation_size;
    const auto batch = [&](int obs_size, int next_obs_size, int action, int batch_episode) {
      cf::ExperienceBatch b;
      b.robot_id = 0;
      b.episode = batch_episode;
      b.sequence = 0;
      b.source = 999;
      b.last_of_episode = true;
      for (int i = 0; i < 3; ++i) {
        core::learning::Transition t;
        t.obs = Eigen::VectorXf::Constant(obs_size, 0.5f);
        t.next_obs = Eigen::VectorXf::Constant(i == 2 ? next_obs_size : obs_size, 0.5f);
        t.action = action;
        t.reward = 1.0;
        b.transitions.push_back(t);
      }
      wire::ExperienceMessage message;
      message.Fill(b, run_id_);
      experience_.Write(message.msg());
    };
    batch(3, 3, 0, episode);                                       // shape: 3 values, not obs
    batch(obs, obs - 1, 0, episode);                               // shape: mixed lengths
    batch(obs, obs, 999, episode);                                 // range: action 999
    batch(obs, obs, 0, std::numeric_limits<std::int32_t>::max());  // range: episode 2^31-1
    batch(obs, obs, 0, episode);                                   // foreign: not robot 0's agent
  }

  void WriteMalformedPolicies() {
    const cf::ObservationConfig observation = cf::MakeObservationConfig(config_.learning);
    core::math::Rng init(5);
    core::learning::QLearner learner(cf::ObservationSize(observation), shape_.num_actions,
                                     cf::MakeQLearnerConfig(config_.run.policy, config_.learning),
                                     init);
    const core::learning::QPolicySnapshot good = learner.Latest();
    const auto write = [&](auto&& Break) {
      core::learning::QPolicySnapshot s = good;
      s.version = 1;
      Break(&s);
      wire::PolicyMessage message;
      message.Fill(s, 0, run_id_);
      policy_.Write(message.msg());
    };
    using Snapshot = core::learning::QPolicySnapshot;
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    write([](Snapshot* s) { s->posteriors[0].precision_cholesky(0, 0) = 0.0; });
    write([](Snapshot* s) { s->posteriors[1].precision_cholesky(3, 3) = -1.0; });
    write([](Snapshot* s) { s->prior.lambda_prior = -1.0; });
    write([](Snapshot* s) { s->posteriors[2].phi_y[1] = kNaN; });
    write([](Snapshot* s) { s->network.values[7] = std::numeric_limits<float>::quiet_NaN(); });
    write([](Snapshot* s) { s->version = 4294967295u; });  // well formed: provenance's
    policy_.WaitForAcks(seconds(5));
  }

  void WriteMalformedStates(int episode, int tick) {
    const auto state = [&](int robot, double px) {
      return swarm_wire_AgentState{
          static_cast<std::uint32_t>(robot), run_id_, episode, tick, px, 0.0, 0.0, 0.0};
    };
    robot0_state_.Write(state(0, std::numeric_limits<double>::quiet_NaN()));
    robot1_state_.Write(state(1, 1000.0));  // well formed: provenance's
  }

 private:
  std::uint64_t run_id_;
  const core::config::RunConfig& config_;
  wire::RunShape shape_;
  wire::Participant participant_;
  wire::Topic<swarm_wire_Experience> experience_topic_;
  wire::Topic<swarm_wire_Policy> policy_topic_;
  wire::Topic<swarm_wire_AgentState> agent_state_topic_;
  wire::Topic<swarm_wire_WorldState> world_state_topic_;
  wire::Publisher publisher_;
  wire::Publisher robot0_publisher_;
  wire::Publisher robot1_publisher_;
  wire::Subscriber subscriber_;
  wire::Writer<swarm_wire_Experience> experience_;
  wire::Writer<swarm_wire_Policy> policy_;
  wire::Writer<swarm_wire_AgentState> robot0_state_;
  wire::Writer<swarm_wire_AgentState> robot1_state_;
  wire::Reader<swarm_wire_WorldState> watch_;
  std::pair<int, int> tick_{-1, -1};
};

// A participant with agent 1's identity in a --secure run: it may write agent_state in robot 1's
// partition and experience, and read world_state (idl/files/security_documents.cpp, RunGrants).
class ImpostorOfAgent1 {
 public:
  ImpostorOfAgent1(int domain, std::uint64_t run_id, const fs::path& run_dir, int observation_size)
      : run_id_(run_id),
        observation_size_(observation_size),
        participant_(domain, wire::MakeCycloneConfig(Params(run_dir))),
        experience_topic_(wire::ExperienceTopic(participant_)),
        agent_state_topic_(wire::AgentStateTopic(participant_)),
        world_state_topic_(wire::WorldStateTopic(participant_)),
        publisher_(participant_, {}),
        robot1_publisher_(participant_, {wire::RobotPartition(1)}),
        subscriber_(participant_, {}),
        experience_(publisher_, experience_topic_, wire::ExperienceQos()),
        robot1_state_(robot1_publisher_, agent_state_topic_, wire::AgentStateQos()),
        watch_(subscriber_, world_state_topic_, wire::WorldStateMonitorQos()) {}

  // The learner reads experience; robots 0, 2 and 3 read robot 1's agent_state.
  bool Matched() const { return experience_.Matched() >= 1 && robot1_state_.Matched() >= 3; }

  std::pair<int, int> Tick() {
    watch_.TakeAll([&](const swarm_wire_WorldState& m) {
      if (m.run_id == run_id_ && m.phase == swarm_wire_kPhaseTick) tick_ = {m.episode, m.tick};
    });
    return tick_;
  }

  void WriteMalformed(int episode, int tick) {
    robot1_state_.Write(swarm_wire_AgentState{1, run_id_, episode, tick,
                                              std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0,
                                              0.0});
    cf::ExperienceBatch b;
    b.robot_id = 1;
    b.episode = episode;
    b.last_of_episode = true;
    core::learning::Transition t;
    t.obs = Eigen::VectorXf::Constant(observation_size_, 0.5f);
    t.next_obs = t.obs;
    t.action = 999;
    b.transitions = {t};
    wire::ExperienceMessage message;
    message.Fill(b, run_id_);
    experience_.Write(message.msg());
    experience_.WaitForAcks(seconds(5));
  }

 private:
  static wire::CycloneConfigParams Params(const fs::path& run_dir) {
    const fs::path sec = run_dir / "security";
    wire::SecurityFiles agent1;
    agent1.identity_ca = agent1.permissions_ca = sec / "ca_cert.pem";
    agent1.identity_certificate = sec / "agent_1" / "cert.pem";
    agent1.private_key = sec / "agent_1" / "key.pem";
    agent1.governance = sec / "governance.p7s";
    agent1.permissions = sec / "permissions.p7s";
    wire::CycloneConfigParams params{.participants = 10};
    params.security = agent1;
    return params;
  }

  std::uint64_t run_id_;
  int observation_size_;
  wire::Participant participant_;
  wire::Topic<swarm_wire_Experience> experience_topic_;
  wire::Topic<swarm_wire_AgentState> agent_state_topic_;
  wire::Topic<swarm_wire_WorldState> world_state_topic_;
  wire::Publisher publisher_;
  wire::Publisher robot1_publisher_;
  wire::Subscriber subscriber_;
  wire::Writer<swarm_wire_Experience> experience_;
  wire::Writer<swarm_wire_AgentState> robot1_state_;
  wire::Reader<swarm_wire_WorldState> watch_;
  std::pair<int, int> tick_{-1, -1};
};

std::uint64_t Count(const nlohmann::json& m, const char* part, const char* reason) {
  return m[part]["dropped_by_reason"][reason].get<std::uint64_t>();
}

TEST(SwarmMalformedSamples, EachKindIsDroppedAndCountedAndTheRunIsUnchanged) {
  const std::string dir = MakeTempDir("malformed");
  const std::string config_path = LearningConfig(dir);
  core::config::RunConfig config = runfiles::LoadRunConfig(config_path);
  config.run.episodes = kEpisodes;
  const std::string out = dir + "/dds";
  Process swarm({kSwarm, "run", config_path, "--out", out, "--progress", "off", "--episodes",
                 std::to_string(kEpisodes)});
  const auto deadline = std::chrono::steady_clock::now() + seconds(120);
  const RunIds ids = WaitForRunIds(out, seconds(60));
  ASSERT_GE(ids.domain, 0) << "no world log";
  Insider insider(ids.domain, ids.run_id, config);
  while (!insider.Matched()) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline)
        << "the insider never matched: " << insider.MatchReport() << "\n"
        << ReadFile(out + "/logs/world.log");
    std::this_thread::sleep_for(milliseconds(10));
  }
  // Mid-episode (tick 2 or later), early enough that every agent commands again after it (the
  // commands carry the agents' drop counts to the world).
  std::pair<int, int> tick = insider.Tick();
  while (tick.second < 2) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the insider saw no tick";
    std::this_thread::sleep_for(milliseconds(2));
    tick = insider.Tick();
  }
  ASSERT_LT(tick.first, kEpisodes - 2) << "the insider joined too late to attack";
  insider.WriteMalformedStates(tick.first, tick.second);
  insider.WriteMalformedExperience(tick.first);
  insider.WriteMalformedPolicies();

  const ProcessResult r = swarm.Wait(seconds(180));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_EQ(m["episodes"], kEpisodes);
  EXPECT_EQ(m["restarts"], 0);  // nothing crashed on a sample
  // The learner published once per episode, and every episode was played with its version
  // (the world records the smallest version per episode): the outsider's 4294967295 was never
  // adopted, nor did it stall a sync wait.
  EXPECT_EQ(m["learner"]["final_version"], kEpisodes);
  EXPECT_EQ(m["learner"]["incomplete_episodes"], 0);
  // Counts: every endpoint is reliable and nothing restarted, so each reader takes each of the
  // insider's samples exactly once; the agents report theirs with their next command (the run
  // has episodes left after the attack). The learner: 2 shape, 2 range, 1 foreign experience.
  EXPECT_EQ(Count(m, "learner", "shape"), 2u);
  EXPECT_EQ(Count(m, "learner", "range"), 2u);
  EXPECT_EQ(Count(m, "learner", "foreign"), 1u);
  EXPECT_EQ(m["learner"]["dropped_samples"], 5);
  // The agents: 6 models x 4 processes, and robot 0's NaN state and robot 1's far one at their
  // 3 readers each.
  EXPECT_EQ(Count(m, "dds", "not_positive_definite"), 2u * kAgentProcesses);
  EXPECT_EQ(Count(m, "dds", "prior"), 1u * kAgentProcesses);
  EXPECT_EQ(Count(m, "dds", "non_finite"), 2u * kAgentProcesses + 3u);
  EXPECT_EQ(Count(m, "dds", "foreign"), 1u * kAgentProcesses + 3u);
  EXPECT_EQ(Count(m, "dds", "shape"), 0u);
  EXPECT_EQ(m["dds"]["dropped_samples"], 2 * kAgentProcesses + kAgentProcesses +
                                             (2 * kAgentProcesses + 3) + (kAgentProcesses + 3));
  // Logged once per kind, not once per sample.
  const std::string learner_log = ReadFile(out + "/logs/learner.log");
  std::size_t range_lines = 0;
  for (std::size_t at = learner_log.find("experience sample (range)"); at != std::string::npos;
       at = learner_log.find("experience sample (range)", at + 1)) {
    ++range_lines;
  }
  EXPECT_EQ(range_lines, 1u) << learner_log;

  // The undisturbed twin: the in-process run of the same config.
  const ProcessResult inproc = Swarm({"run", config_path, "--out", dir + "/inproc", "--episodes",
                                      std::to_string(kEpisodes), "--transport", "inproc"});
  ASSERT_EQ(inproc.exit_code, 0) << inproc.output;
  ExpectSameResults(out, dir + "/inproc", "disturbed DDS run vs undisturbed in-process run");
  EXPECT_TRUE(ReadFile(out + "/checkpoints/policy.ckpt") ==
              ReadFile(dir + "/inproc/checkpoints/policy.ckpt"));
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(SwarmMalformedSamples, UnderSecurityAnAgentsOwnIdentityOnlyGetsItsSamplesDropped) {
  if (wire::SecurityPluginDir().empty()) {
    GTEST_SKIP() << "Cyclone's security plugins are not installed";
  }
  // The impostor's own handshakes take seconds and the run does not wait for them: on a quiet
  // machine it matched in episode 1-2 of 6, but beside two CPU hogs the run was in episode 5 of 6
  // by then. 40 episodes (about 0.3 s each here) leave it a window some 8 times that wide.
  constexpr int kSecureEpisodes = 40;
  const std::string dir = MakeTempDir("malformed_secure");
  const std::string config_path = LearningConfig(dir);
  core::config::RunConfig config = runfiles::LoadRunConfig(config_path);
  config.run.episodes = kSecureEpisodes;
  const std::string out = dir + "/dds";
  Process swarm({kSwarm, "run", config_path, "--out", out, "--progress", "off", "--episodes",
                 std::to_string(kSecureEpisodes), "--secure"});
  // Generous: the run's credentials and handshakes come first, on a machine that may be busy.
  const auto deadline = std::chrono::steady_clock::now() + seconds(180);
  const RunIds ids = WaitForRunIds(out, seconds(120));
  ASSERT_GE(ids.domain, 0) << "no world log";
  ImpostorOfAgent1 impostor(ids.domain, ids.run_id, out,
                            wire::MakeRunShape(config).observation_size);
  while (!impostor.Matched()) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline)
        << "the impostor never matched\n"
        << ReadFile(out + "/logs/world.log");
    std::this_thread::sleep_for(milliseconds(10));
  }
  std::pair<int, int> tick = impostor.Tick();
  while (tick.second < 2) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the impostor saw no tick";
    std::this_thread::sleep_for(milliseconds(2));
    tick = impostor.Tick();
  }
  ASSERT_LT(tick.first, kSecureEpisodes - 2) << "the impostor joined too late to attack";
  impostor.WriteMalformed(tick.first, tick.second);

  const ProcessResult r = swarm.Wait(seconds(240));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_EQ(m["episodes"], kSecureEpisodes);
  EXPECT_EQ(m["restarts"], 0);
  EXPECT_EQ(m["learner"]["final_version"], kSecureEpisodes);
  // Exactly once each (reliable endpoints, nothing restarted): the learner drops the batch as
  // range (action 999 is checked before provenance), robots 0, 2, 3 the NaN state as non_finite.
  EXPECT_EQ(Count(m, "learner", "range"), 1u);
  EXPECT_EQ(m["learner"]["dropped_samples"], 1);
  EXPECT_EQ(Count(m, "dds", "non_finite"), 3u);
  EXPECT_EQ(m["dds"]["dropped_samples"], 3);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
