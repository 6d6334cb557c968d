#include "orchestrator/run_node.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/formation/types.hpp"
#include "idl/cyclone_config.hpp"
#include "idl/domain_claim.hpp"
#include "idl/entities.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "learner/learner_report.hpp"
#include "orchestrator/launch_plan.hpp"
#include "orchestrator/network_isolation.hpp"
#include "orchestrator/progress.hpp"
#include "orchestrator/run_security.hpp"
#include "idl/files/run_stats.hpp"
#include "idl/files/security_documents.hpp"

namespace swarm::orchestrator {

namespace {

using Clock = std::chrono::steady_clock;

std::int64_t UnixNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Unique per run on this host: pid and launch time (not a random stream: it never touches
// results, it only tells samples of different runs apart).
std::uint64_t MakeRunId(std::int64_t launch_ns) {
  return (static_cast<std::uint64_t>(getpid()) << 40) ^ static_cast<std::uint64_t>(launch_ns);
}

struct OrchestratorEndpoints {
  OrchestratorEndpoints(int domain_id, const std::string& xml)
      : participant(domain_id, xml),
        run_control_topic(wire::RunControlTopic(participant)),
        world_state_topic(wire::WorldStateTopic(participant)),
        publisher(participant, {}),
        subscriber(participant, {}),
        run_control(publisher, run_control_topic, wire::RunControlQos()),
        world_state(subscriber, world_state_topic, wire::WorldStateMonitorQos()) {}
  wire::Participant participant;
  wire::Topic<swarm_wire_RunControl> run_control_topic;
  wire::Topic<swarm_wire_WorldState> world_state_topic;
  wire::Publisher publisher;
  wire::Subscriber subscriber;
  wire::Writer<swarm_wire_RunControl> run_control;
  wire::Reader<swarm_wire_WorldState> world_state;
};

void SendControl(const OrchestratorEndpoints& ep, std::uint64_t run_id, std::uint8_t command,
                 const core::config::RunConfig& config) {
  swarm_wire_RunControl m{};
  m.run_id = run_id;
  m.command = command;
  m.episode_budget = config.run.episodes;
  m.mode = config.runtime.mode == core::config::RuntimeMode::kRealtime ? swarm_wire_kModeRealtime
                                                                       : swarm_wire_kModeLockstep;
  ep.run_control.Write(m);
}

// Progress from the monitor view of world_state: ticks counted per (episode, tick) seen; and
// since when each robot has been flagged held without a break (the hung-agent watch).
struct ProgressState {
  int episode{0};
  int last_tick{0};
  std::int64_t ticks_before_episode{0};
  int collisions{0};
  int last_counted_end_episode{-1};
  std::vector<std::optional<Clock::time_point>> held_since;
};

void UpdateProgress(const OrchestratorEndpoints& ep, std::uint64_t run_id, ProgressState* s) {
  ep.world_state.TakeAll([&](const swarm_wire_WorldState& m) {
    if (m.run_id != run_id) return;
    if (s->held_since.size() < m.robots._length) s->held_since.resize(m.robots._length);
    for (std::uint32_t i = 0; i < m.robots._length; ++i) {
      if (!m.robots._buffer[i].held) {
        s->held_since[i].reset();
      } else if (!s->held_since[i]) {
        s->held_since[i] = Clock::now();
      }
    }
    if (m.episode != s->episode) {
      s->ticks_before_episode += s->last_tick;
      s->episode = m.episode;
    }
    s->last_tick = m.tick;
    if (m.end == static_cast<std::uint8_t>(core::formation::EpisodeEnd::kCollision) &&
        s->last_counted_end_episode != m.episode) {
      ++s->collisions;
      s->last_counted_end_episode = m.episode;
    }
  });
}

// An agent process that runs but has not answered for this long is hung (SIGSTOP, a deadlock):
// it is killed so that the supervisor restarts it. Long enough for a restart's discovery.
constexpr auto kHungAgentAfter = std::chrono::milliseconds(1500);

// Kills the agent processes with a robot the world flags held for longer than kHungAgentAfter
// while the process runs (a dead one is the supervisor's business); the process goes with all
// its robots, as they come back together. Returns how many it killed.
int KillHungAgents(const core::config::RunConfig& config, Supervisor& supervisor,
                   ProgressState* s) {
  int killed = 0;
  for (std::size_t robot = 0; robot < s->held_since.size(); ++robot) {
    const int index = AgentIndex(config, static_cast<int>(robot));
    if (!s->held_since[robot] || index >= supervisor.NumChildren()) continue;
    if (Clock::now() - *s->held_since[robot] < kHungAgentAfter) continue;
    if (supervisor.State(index) != ChildState::kRunning) continue;
    std::cerr << "swarm: " << supervisor.Name(index) << " (pid " << supervisor.Pid(index)
              << ") has not answered for " << kHungAgentAfter.count()
              << " ms; killing it so that it is restarted\n";
    kill(supervisor.Pid(index), SIGKILL);
    for (std::size_t other = 0; other < s->held_since.size(); ++other) {
      if (AgentIndex(config, static_cast<int>(other)) == index) s->held_since[other].reset();
    }
    ++killed;
  }
  return killed;
}

// Authentication failures the security plugins of the run's processes logged (a peer with a
// certificate of another CA, an expired or tampered one); Cyclone keeps no counter of its own.
// Participants without credentials are ignored silently and appear nowhere.
std::uint64_t CountHandshakeFailures(const std::filesystem::path& logs) {
  std::uint64_t failures = 0;
  for (const std::filesystem::directory_entry& e : std::filesystem::directory_iterator(logs)) {
    if (e.path().extension() != ".log") continue;
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);) {
      if (line.find("handshake") != std::string::npos &&
          line.find("failed") != std::string::npos) {
        ++failures;
      }
    }
  }
  return failures;
}

}  // namespace

DdsRunOutcome RunOverDds(const RunJob& job, const std::filesystem::path& bin_dir,
                         const SignalWatch& signals) {
  const core::config::RunConfig& config = job.config;
  const auto started = Clock::now();
  const std::int64_t launch_ns = UnixNowNs();
  const std::uint64_t run_id = MakeRunId(launch_ns);
  // Before any DDS entity, thread or child exists (network_isolation.hpp). A run on several
  // hosts must reach them: a private namespace of this machine cannot hold it (Validate refuses
  // `required` with hosts; `auto` skips it).
  const bool multi_host = core::config::IsMultiHost(config.hosts);
  const IsolationOutcome isolation =
      multi_host ? IsolationOutcome{false, "skipped: the run spans several hosts (hosts:)"}
                 : IsolateNetwork(config.runtime.network_isolation);
  if (multi_host && config.runtime.network_isolation == core::config::NetworkIsolation::kAuto) {
    std::cerr << "swarm: note: runtime.network_isolation auto does not apply to a run on "
                 "several hosts; DDS uses the hosts' addresses\n";
  } else if (!isolation.isolated &&
             config.runtime.network_isolation != core::config::NetworkIsolation::kOff) {
    std::cerr << "swarm: warning: the run is not isolated from the network: " << isolation.detail
              << "\n";
  }
  wire::DomainClaim claim(config.runtime.domain_id.value_or(-1));
  wire::CycloneConfigParams cyclone;
  cyclone.participants = LaunchedParticipants(config);
  cyclone.loss_per_mille = config.runtime.test_loss_per_mille;
  const int learner = LearnerIndex(config);
  // The run's processes by role (= process name), and what each may do under DDS Security.
  const std::vector<wire::ProcessGrant> grants = RunProcessGrants(config);
  // DDS Security: one identity per process, made before any of them exists (run_security.hpp).
  std::optional<RunCredentials> credentials;
  double security_setup_s = 0.0;
  if (config.security.enabled) {
    const auto security_started = Clock::now();
    // A resumed run gets new identities: the old ones belong to the run id that ended.
    std::filesystem::remove_all(job.out_dir / "security");
    std::filesystem::create_directories(job.out_dir / "logs");
    credentials.emplace(job.out_dir / "security", claim.DomainId(), grants,
                        job.out_dir / "logs" / "openssl.log");
    security_setup_s = std::chrono::duration<double>(Clock::now() - security_started).count();
  }
  // A run on several hosts: each process binds its host's address and every host is a peer.
  if (multi_host) {
    cyclone.peers.clear();
    for (const core::config::HostConfig& h : config.hosts.machines) {
      cyclone.peers.push_back(h.address);
    }
  }
  const auto xml_for = [&](const std::string& role) {
    wire::CycloneConfigParams p = cyclone;
    if (multi_host) {
      p.interface_address =
          config.hosts.machines.at(static_cast<std::size_t>(ProcessHost(config, role))).address;
    }
    if (credentials) p.security = credentials->For(role);
    return wire::MakeCycloneConfig(p);
  };

  OrchestratorEndpoints ep(claim.DomainId(), xml_for("orchestrator"));
  // Before any child exists: the run's processes obey this writer only (idl/provenance.hpp).
  wire::DeclareIdentity(wire::IdentityFile(job.out_dir / "logs" / "identities", "run_control"),
                        ep.run_control.get());
  // START is transient-local: processes that match later still receive it.
  SendControl(ep, run_id, swarm_wire_kControlStart, config);

  LaunchParams params;
  params.bin_dir = bin_dir;
  params.out_dir = job.out_dir;
  params.config_yaml = job.out_dir / "config.yaml";
  params.domain_id = claim.DomainId();
  params.run_id = run_id;
  params.launch_unix_ns = launch_ns;
  for (const wire::ProcessGrant& g : grants) {
    if (g.role != "orchestrator") params.cyclone_xml[g.role] = xml_for(g.role);
  }
  params.first_episode = job.first_episode;
  params.resume = job.resume;
  if (job.eval) params.serve_checkpoint = job.checkpoint_file;
  Supervisor supervisor;
  for (ProcessSpec& spec : MakeLaunchPlan(config, params)) supervisor.Spawn(std::move(spec));

  DdsRunOutcome outcome;
  ProgressLine progress(job.progress, config.run.episodes);
  ProgressState state;
  int hung_killed = 0;
  bool interrupted = false;
  for (;;) {
    if (const int sig = signals.Pending(); sig != 0) {
      // STOP first: the world ends the episode loop, writes its files and exits; only then, or
      // after the grace period, SIGTERM and SIGKILL for whatever still runs.
      progress.Finish();
      std::cerr << "swarm: signal " << sig << ", stopping the run\n";
      SendControl(ep, run_id, swarm_wire_kControlStop, config);
      interrupted = true;
      break;
    }
    supervisor.Poll(/*allow_restart=*/true);
    // The run is over once the world is down for good (a pending restart is not an end).
    const ChildState world = supervisor.State(kWorldIndex);
    if (world == ChildState::kExited || world == ChildState::kCrashed) break;
    if (const std::optional<int> lost = supervisor.Unrecoverable()) {
      progress.Finish();
      std::cerr << "swarm: " << supervisor.Name(*lost) << " " << supervisor.GiveUpReason(*lost)
                << ", ending the run; see " << supervisor.LogFile(*lost).string() << "\n";
      SendControl(ep, run_id, swarm_wire_kControlStop, config);
      supervisor.TerminateAll(std::chrono::milliseconds(2000));
      outcome.exit_code = 1;
      return outcome;
    }
    UpdateProgress(ep, run_id, &state);
    hung_killed += KillHungAgents(config, supervisor, &state);
    progress.Update(state.episode, state.ticks_before_episode + state.last_tick, state.collisions);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  progress.Finish();

  // Agents leave on the world's run-end sample; STOP catches any that missed it, and tells the
  // learner to write its last checkpoint (also after a signal: a --resume continues from it). The
  // learner may still be training on the last episode.
  SendControl(ep, run_id, swarm_wire_kControlStop, config);
  const auto grace = std::chrono::milliseconds(learner >= 0 ? 60000 : 5000);
  if (!supervisor.WaitAll(grace)) supervisor.TerminateAll(std::chrono::milliseconds(2000));
  const int world_status = supervisor.ExitStatus(kWorldIndex);
  if (interrupted) outcome.exit_code = 130;
  if (!interrupted && world_status != 0) {
    std::cerr << "swarm: the world process failed (status " << world_status << "); see "
              << (job.out_dir / "logs" / "world.log").string() << "\n";
    outcome.exit_code = world_status == 3 ? 3 : 1;
    return outcome;
  }

  const std::filesystem::path stats_path = job.out_dir / "logs" / "world_stats.json";
  RunReport& r = outcome.report;
  r.interrupted = interrupted;
  r.world_restarts = supervisor.RestartsOf(kWorldIndex);
  // An interrupt before the first episode ended leaves no stats: the report is the empty run.
  const runfiles::WorldRunStats stats = std::filesystem::exists(stats_path)
                                            ? runfiles::ReadWorldRunStats(stats_path)
                                            : runfiles::WorldRunStats{};
  r.metrics = stats.metrics;
  r.ticks_per_second = stats.ticks_per_second;
  r.wall_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  r.transport = "dds";
  r.processes = supervisor.NumChildren();
  r.restarts = supervisor.Restarts();
  if (learner >= 0) {
    r.learner_restarts = supervisor.RestartsOf(learner);
    const std::filesystem::path stats = job.out_dir / "logs" / "learner_stats.json";
    if (std::filesystem::exists(stats)) r.learner = learner::ReadLearnerReport(stats);
  }
  DdsFigures dds;
  dds.network_isolation = isolation.detail;
  if (credentials) {
    dds.security = "on: per-run CA, one identity per process, signed permissions; "
                   "discovery, liveliness, submessages and payloads encrypted (AES-GCM)";
    dds.security_setup_seconds = security_setup_s;
    dds.security_handshake_failures = CountHandshakeFailures(job.out_dir / "logs");
  }
  dds.domain_id = claim.DomainId();
  dds.discovery_seconds = stats.discovery_seconds;
  dds.tick_latency_p50_us = stats.tick_latency_p50_us;
  dds.tick_latency_p99_us = stats.tick_latency_p99_us;
  dds.tick_latency_max_us = stats.tick_latency_max_us;
  dds.held_commands = stats.held_commands;
  dds.missed_neighbour_states = stats.missed_neighbour_states;
  dds.unresponsive_events = stats.unresponsive_events;
  dds.dropped_samples = stats.dropped_samples;
  dds.world_state_resends = stats.world_state_resends;
  dds.safe_hold_robots = stats.unresponsive_at_end;
  dds.hung_agents_killed = hung_killed;
  dds.mode = stats.mode;
  dds.peak_world_state_readers = stats.peak_world_state_readers;
  dds.peak_command_writers = stats.peak_command_writers;
  r.dds = dds;
  return outcome;
}

}  // namespace swarm::orchestrator
