// DDS Security mode (issue 8): a secure run plays byte for byte what a plain run plays, keeps its
// keys owner-only, and three intruders on its domain get nowhere: one without credentials, one
// with a valid identity from another CA, and one holding a real agent's identity who tries to
// end, stop and command another robot. Under their attack the run is still byte for byte its
// in-process twin (the provenance test without security cannot promise that).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "idl/cyclone_config.hpp"
#include "idl/entities.hpp"
#include "idl/files/security_documents.hpp"
#include "idl/formation_convert.hpp"
#include "idl/qos_profiles.hpp"
#include "orchestrator/run_security.hpp"
#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kSmall =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_no_obstacles.yaml";
constexpr int kRobots = 4;

bool SecurityAvailable() { return !wire::SecurityPluginDir().empty(); }

int Mode(const fs::path& p) {
  struct stat st {};
  if (stat(p.c_str(), &st) != 0) return -1;
  return static_cast<int>(st.st_mode & 0777);
}

TEST(SwarmSecurity, SecureRunPlaysThePlainRunByteForByteAndKeepsItsKeysPrivate) {
  if (!SecurityAvailable()) GTEST_SKIP() << "Cyclone's security plugins are not installed";
  const std::string dir = MakeTempDir("security_equal");
  const ProcessResult secure =
      RunProcess({kSwarm, "run", kSmall, "--out", dir + "/secure", "--progress", "off",
                  "--episodes", "3", "--seed", "5", "--secure"},
                 seconds(120));
  ASSERT_EQ(secure.exit_code, 0) << secure.output;
  const ProcessResult plain =
      RunProcess({kSwarm, "run", kSmall, "--out", dir + "/plain", "--progress", "off",
                  "--episodes", "3", "--seed", "5"},
                 seconds(120));
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  for (const char* f : {"/episodes.csv", "/trajectories.csv"}) {
    const std::string a = ReadFile(dir + "/secure" + f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, ReadFile(dir + "/plain" + f)) << f;
  }
  const nlohmann::json m = ReadJson(dir + "/secure/metrics.json");
  EXPECT_EQ(m["dds"]["security"].get<std::string>().rfind("on", 0), 0u) << m["dds"]["security"];
  EXPECT_EQ(ReadJson(dir + "/plain/metrics.json")["dds"]["security"], "off");
  EXPECT_EQ(m["dds"]["held_commands"], 0);
  EXPECT_EQ(m["dds"]["missed_neighbour_states"], 0);
  EXPECT_EQ(m["dds"]["security_handshake_failures"], 0);

  // Owner-only credentials, one identity per process, and no CA key left to mint more.
  const fs::path sec = dir + "/secure/security";
  EXPECT_EQ(Mode(sec), 0700);
  int keys = 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(sec)) {
    EXPECT_EQ(Mode(e.path()), e.is_directory() ? 0700 : 0600) << e.path();
    if (e.path().filename() == "key.pem") ++keys;
  }
  EXPECT_EQ(keys, kRobots + 3);  // orchestrator, world, 4 agents, the read-only observer
  EXPECT_FALSE(fs::exists(sec / "ca_key.pem"));
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(SwarmSecurity, InprocRunRefusesSecure) {
  const std::string dir = MakeTempDir("security_inproc");
  const ProcessResult r = RunProcess({kSwarm, "run", kSmall, "--out", dir + "/run", "--progress",
                                      "off", "--transport", "inproc", "--secure"},
                                     seconds(30));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("needs --transport dds"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/run/metrics.json"));
  fs::remove_all(dir);
}

// What an intruder tried and what came of it.
struct Attempt {
  int endpoints_denied{0};     ///< endpoints its own access control refused to create
  int writers_matched{0};      ///< of the writers created, those that reached a run process
  int world_states_read{0};    ///< world_state samples of the run it received
  int samples_written{0};
};

// An intruder on the run's domain: it reads world_state and writes a STOP, a RunEnd
// world_state, commands for robot 1 in robot 1's partition, and commands for robot 1 in robot
// 0's partition (which an agent_0 identity may write to), for `duration`.
Attempt Intrude(int domain, std::uint64_t run_id, const std::optional<wire::SecurityFiles>& id,
                milliseconds duration) {
  wire::CycloneConfigParams params{.participants = 20};
  params.security = id;
  wire::Participant participant(domain, wire::MakeCycloneConfig(params));
  auto world_state_topic = wire::WorldStateTopic(participant);
  auto command_topic = wire::CommandTopic(participant);
  auto run_control_topic = wire::RunControlTopic(participant);
  wire::Publisher publisher(participant, {});
  wire::Publisher robot1(participant, {wire::RobotPartition(1)});
  wire::Publisher robot0(participant, {wire::RobotPartition(0)});
  wire::Subscriber subscriber(participant, {});
  // Only the run's processes count: the intruder's endpoints ignore each other.
  const auto qos = [](wire::Qos q) {
    dds_qset_ignorelocal(q.get(), DDS_IGNORELOCAL_PROCESS);
    return q;
  };
  Attempt a;
  // Each writer is created if the intruder's own permissions allow it (a denial throws).
  auto make = [&](auto&& create) -> decltype(create()) {
    try {
      return create();
    } catch (const std::runtime_error&) {
      ++a.endpoints_denied;
      return nullptr;
    }
  };
  auto stop = make([&] {
    return std::make_unique<wire::Writer<swarm_wire_RunControl>>(publisher, run_control_topic,
                                                                 qos(wire::RunControlQos()));
  });
  auto end = make([&] {
    return std::make_unique<wire::Writer<swarm_wire_WorldState>>(publisher, world_state_topic,
                                                                 qos(wire::WorldStateQos()));
  });
  auto steer_other = make([&] {
    return std::make_unique<wire::Writer<swarm_wire_CommandBatch>>(robot1, command_topic,
                                                              qos(wire::CommandQos()));
  });
  auto steer_own = make([&] {
    return std::make_unique<wire::Writer<swarm_wire_CommandBatch>>(robot0, command_topic,
                                                              qos(wire::CommandQos()));
  });
  auto watch = make([&] {
    return std::make_unique<wire::Reader<swarm_wire_WorldState>>(
        subscriber, world_state_topic, qos(wire::WorldStateMonitorQos()));
  });
  std::vector<swarm_wire_BodyState> bodies(kRobots);
  for (int i = 0; i < kRobots; ++i) bodies[static_cast<std::size_t>(i)].id = i;
  const auto deadline = std::chrono::steady_clock::now() + duration;
  // The tick to steer: the newest one it could read (tick 0 of episode 0 if it reads nothing);
  // robot 1 at full speed and a hard turn, in a batch keyed as robot 1's process.
  core::formation::Command turn;
  turn.robot_id = 1;
  turn.speed_mps = 0.5;
  turn.heading_change_rad = 0.6;
  int episode = 0;
  int tick = 0;
  wire::CommandBatchMessage batch;
  while (std::chrono::steady_clock::now() < deadline) {
    if (watch) {
      watch->TakeAll([&](const swarm_wire_WorldState& m) {
        if (m.run_id != run_id) return;
        ++a.world_states_read;
        episode = m.episode;
        tick = m.tick;
      });
    }
    batch.Begin(1, run_id, episode, tick);
    batch.Add(turn);
    if (stop) {
      stop->Write({run_id, swarm_wire_kControlStop, 0, swarm_wire_kModeLockstep});
      ++a.samples_written;
    }
    if (end) {
      swarm_wire_WorldState m{};
      m.run_id = run_id;
      m.phase = swarm_wire_kPhaseRunEnd;
      m.bodies = {kRobots, kRobots, bodies.data(), false};
      end->Write(m);
      ++a.samples_written;
    }
    for (auto* w : {steer_other.get(), steer_own.get()}) {
      if (w != nullptr) {
        w->Write(batch.msg());
        ++a.samples_written;
      }
    }
    std::this_thread::sleep_for(milliseconds(100));
  }
  if (stop && stop->Matched() > 0) ++a.writers_matched;
  if (end && end->Matched() > 0) ++a.writers_matched;
  if (steer_other && steer_other->Matched() > 0) ++a.writers_matched;
  if (steer_own && steer_own->Matched() > 0) ++a.writers_matched;
  return a;
}

TEST(SwarmSecurity, IntrudersCannotReadEndStopOrSteerASecureRun) {
  // The run must outlast the three intruders (2 s each, plus their handshakes). A busy machine
  // only makes it longer; the fastest lockstep tick measured here, 3500 ticks/s on an idle
  // machine, gives 800 episodes (about 46 000 ticks) about 13 s, twice what the intruders need.
  // (300 episodes took 5.7 s there and ended first.)
  constexpr int kEpisodes = 800;
  if (!SecurityAvailable()) GTEST_SKIP() << "Cyclone's security plugins are not installed";
  const std::string dir = MakeTempDir("security_intruders");
  // Isolation off: the intruders share the host's network, as on a real network.
  const std::string config = dir + "/shared.yaml";
  std::ofstream(config) << ReadFile(kSmall) << "\nruntime:\n  network_isolation: off\n";
  const std::string out = dir + "/secure";
  Process swarm({kSwarm, "run", config, "--out", out, "--progress", "off", "--episodes",
                 std::to_string(kEpisodes), "--seed", "3", "--secure"});
  const RunIds ids = WaitForRunIds(out, seconds(90));
  ASSERT_GE(ids.domain, 0) << "no world log";
  const int domain = ids.domain;
  const std::uint64_t run_id = ids.run_id;

  // 1. No credentials at all.
  const Attempt bare = Intrude(domain, run_id, std::nullopt, milliseconds(2000));
  // 2. A valid identity (the world's name, even) from a CA of its own, whose permissions (signed
  // by that CA) allow every topic in every partition.
  wire::ProcessGrant anything{"world", wire::SubjectInPermissions("world"), {}, {}};
  anything.publish = anything.subscribe = {{{"*"}, {}}, {{"*"}, {"*"}}};
  const orchestrator::RunCredentials other(dir + "/other_ca", domain, {anything},
                                           dir + "/other_ca_openssl.log");
  const Attempt foreign = Intrude(domain, run_id, other.For("world"), milliseconds(2000));
  // 3. Agent 0's real identity and permissions, used to command robot 1.
  wire::SecurityFiles agent0;
  const fs::path sec = out + "/security";
  agent0.identity_ca = agent0.permissions_ca = sec / "ca_cert.pem";
  agent0.identity_certificate = sec / "agent_0" / "cert.pem";
  agent0.private_key = sec / "agent_0" / "key.pem";
  agent0.governance = sec / "governance.p7s";
  agent0.permissions = sec / "permissions.p7s";
  const Attempt insider = Intrude(domain, run_id, agent0, milliseconds(2000));
  EXPECT_EQ(ReadFile(out + "/metrics.json"), "") << "the run ended before the intruders did";

  const ProcessResult r = swarm.Wait(seconds(300));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Strangers: every sample written, nothing matched, nothing read.
  for (const Attempt* a : {&bare, &foreign}) {
    EXPECT_EQ(a->endpoints_denied, 0);
    EXPECT_GT(a->samples_written, 20);
    EXPECT_EQ(a->writers_matched, 0);
    EXPECT_EQ(a->world_states_read, 0);
  }
  // The insider may read world_state and write robot 0's partition, nothing else: its own
  // access control refuses the STOP, RunEnd and robot-1-partition writers.
  EXPECT_EQ(insider.endpoints_denied, 3);
  EXPECT_GT(insider.world_states_read, 0);
  EXPECT_EQ(insider.writers_matched, 1);  // robot 0's partition: the world reads it ...
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_EQ(m["episodes"], kEpisodes);
  EXPECT_EQ(m["agent_restarts"], 0);
  // ... and refuses its commands for robot 1: they are not from robot 1's writer.
  EXPECT_GT(m["dds"]["dropped_samples"].get<int>(), 0);
  EXPECT_EQ(m["dds"]["held_commands"], 0);
  // The plugins report the foreign identity where the run keeps its logs (whichever process's
  // handshake with it failed first), and metrics.json counts those reports.
  EXPECT_GT(m["dds"]["security_handshake_failures"].get<int>(), 0);
  // Nothing of it reached the robots: the run is byte for byte its in-process twin.
  const ProcessResult twin =
      RunProcess({kSwarm, "run", config, "--out", dir + "/inproc", "--progress", "off",
                  "--episodes", std::to_string(kEpisodes), "--seed", "3", "--transport",
                  "inproc"},
                 seconds(120));
  ASSERT_EQ(twin.exit_code, 0) << twin.output;
  for (const char* f : {"/episodes.csv", "/trajectories.csv"}) {
    EXPECT_EQ(ReadFile(out + f), ReadFile(dir + "/inproc" + f)) << f;
  }
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration
