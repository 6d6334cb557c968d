#include "orchestrator/run_node.hpp"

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
#include "idl/formation_convert.hpp"
#include "idl/run_shape.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/topic_names.hpp"
#include "learner/learner_report.hpp"
#include "orchestrator/hung_agent_watch.hpp"
#include "orchestrator/launch_plan.hpp"
#include "orchestrator/live_view.hpp"
#include "orchestrator/network_isolation.hpp"
#include "orchestrator/observer_file.hpp"
#include "orchestrator/progress.hpp"
#include "orchestrator/run_end_check.hpp"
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

// The monitor reads the world's progress view of world_state (the header and the held robots:
// world_sim/world_state_writers_node.hpp) every tick, and the whole snapshot only for a live
// view: in a sharded run the world then sends no whole snapshot at all (about 100 kB a tick at
// 1024 robots).
struct OrchestratorEndpoints {
  OrchestratorEndpoints(int domain_id, const std::string& xml, bool watch)
      : participant(domain_id, xml),
        run_control_topic(wire::RunControlTopic(participant)),
        world_state_topic(wire::WorldStateTopic(participant)),
        publisher(participant, {}),
        subscriber(participant, {}),
        progress_subscriber(participant, {wire::kWorldProgressPartition}),
        run_control(publisher, run_control_topic, wire::RunControlQos()),
        progress(progress_subscriber, world_state_topic, wire::WorldStateMonitorQos()) {
    if (watch) whole.emplace(subscriber, world_state_topic, wire::WorldStateMonitorQos());
  }
  wire::Participant participant;
  wire::Topic<swarm_wire_RunControl> run_control_topic;
  wire::Topic<swarm_wire_WorldState> world_state_topic;
  wire::Publisher publisher;
  wire::Subscriber subscriber;           // default partition: the whole snapshot
  wire::Subscriber progress_subscriber;  // wire::kWorldProgressPartition
  wire::Writer<swarm_wire_RunControl> run_control;
  wire::Reader<swarm_wire_WorldState> progress;
  std::optional<wire::Reader<swarm_wire_WorldState>> whole;  // with --watch only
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
// for the hung-agent watch (orchestrator/hung_agent_watch.hpp) since when each robot has been
// flagged held without a break and the tick the world waits for.
struct ProgressState {
  int episode{0};
  int last_tick{0};
  std::int64_t ticks_before_episode{0};
  int collisions{0};
  int last_counted_end_episode{-1};
  HungAgentWatch watch;
};

// The progress state from the progress view's samples (a robot it does not carry is not held),
// and with --watch the live view's tap (orchestrator/live_view_feed.hpp): each whole snapshot
// is offered after the checks every world_state reader makes (a malformed one is left out of
// the view; the world counts what it sends).
void UpdateProgress(const OrchestratorEndpoints& ep, std::uint64_t run_id, ProgressState* s,
                    const wire::RunShape& shape, LiveView* live) {
  if (live && ep.whole) {
    ep.whole->TakeAll([&](const swarm_wire_WorldState& m) {
      if (m.run_id != run_id) return;
      const wire::Checked<core::formation::WorldSnapshot> snapshot = wire::FromWire(m, shape);
      if (snapshot.ok()) live->Feed().Offer(snapshot.value());
    });
  }
  std::vector<bool> held(static_cast<std::size_t>(shape.robots));
  ep.progress.TakeAll([&](const swarm_wire_WorldState& m) {
    if (m.run_id != run_id) return;
    held.assign(held.size(), false);
    for (std::uint32_t i = 0; i < m.robots._length; ++i) {
      const swarm_wire_RobotOutcome& r = m.robots._buffer[i];
      if (r.robot_id < held.size() && r.held) held[r.robot_id] = true;
    }
    std::vector<std::optional<Clock::time_point>>& held_since = s->watch.held_since;
    held_since.resize(held.size());
    for (std::size_t i = 0; i < held.size(); ++i) {
      if (!held[i]) {
        held_since[i].reset();
      } else if (!held_since[i]) {
        held_since[i] = Clock::now();
      }
    }
    const bool answered = m.phase == swarm_wire_kPhaseTick &&
                          m.end == static_cast<std::uint8_t>(core::formation::EpisodeEnd::kNone);
    s->watch.awaited = answered ? std::optional(runfiles::TickPosition{m.episode, m.tick})
                                : std::nullopt;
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

// How often the orchestrator polls its children, the monitor view and the signals.
constexpr auto kWatchPeriod = std::chrono::milliseconds(20);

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

// The run's network: isolation, the claimed domain, each process's Cyclone XML and, with
// --secure, the credentials. Built before any DDS entity, thread or child exists
// (network_isolation.hpp); the domain stays claimed while it lives.
class RunNetwork {
 public:
  explicit RunNetwork(const RunJob& job)
      : config_(job.config),
        multi_host_(core::config::IsMultiHost(config_.hosts)),
        // A run on several hosts must reach them: a private namespace of this machine cannot
        // hold it (Validate refuses `required` with hosts; `auto` skips it).
        isolation_(multi_host_
                       ? IsolationOutcome{false, "skipped: the run spans several hosts (hosts:)"}
                       : IsolateNetwork(config_.runtime.network_isolation)),
        claim_(config_.runtime.domain_id.value_or(-1)),
        grants_(RunProcessGrants(config_)) {
    if (multi_host_ && config_.runtime.network_isolation == core::config::NetworkIsolation::kAuto) {
      std::cerr << "swarm: note: runtime.network_isolation auto does not apply to a run on "
                   "several hosts; DDS uses the hosts' addresses\n";
    } else if (!isolation_.isolated &&
               config_.runtime.network_isolation != core::config::NetworkIsolation::kOff) {
      std::cerr << "swarm: warning: the run is not isolated from the network: "
                << isolation_.detail << "\n";
    }
    cyclone_.participants = LaunchedParticipants(config_);
    cyclone_.loss_per_mille = config_.runtime.test_loss_per_mille;
    // DDS Security: one identity per process, made before any of them exists (run_security.hpp).
    if (config_.security.enabled) {
      const auto security_started = Clock::now();
      // A resumed run gets new identities: the old ones belong to the run id that ended.
      std::filesystem::remove_all(job.out_dir / "security");
      std::filesystem::create_directories(job.out_dir / "logs");
      // The run's processes, and a read-only observer for `swarm echo --secure`.
      std::vector<wire::ProcessGrant> identities = grants_;
      identities.push_back(ObserverGrant());
      credentials_.emplace(job.out_dir / "security", claim_.DomainId(), identities,
                           job.out_dir / "logs" / "openssl.log");
      security_setup_s_ = std::chrono::duration<double>(Clock::now() - security_started).count();
    }
    // A run on several hosts: each process binds its host's address and every host is a peer.
    if (multi_host_) {
      cyclone_.peers.clear();
      for (const core::config::HostConfig& h : config_.hosts.machines) {
        cyclone_.peers.push_back(h.address);
      }
    }
  }

  int DomainId() const { return claim_.DomainId(); }
  /// The run's processes by role (= process name), and what each may do under DDS Security.
  const std::vector<wire::ProcessGrant>& Grants() const { return grants_; }
  const IsolationOutcome& Isolation() const { return isolation_; }
  const std::optional<RunCredentials>& Credentials() const { return credentials_; }
  double SecuritySetupSeconds() const { return security_setup_s_; }

  /// The Cyclone XML of an observer (`swarm echo`, orchestrator/topic_echo.hpp): the
  /// orchestrator's network settings, and with security the observer's read-only identity.
  std::string ObserverXml() const {
    wire::CycloneConfigParams p = cyclone_;
    if (multi_host_) {
      p.interface_address = config_.hosts.machines
                                .at(static_cast<std::size_t>(ProcessHost(config_, "orchestrator")))
                                .address;
    }
    if (credentials_) p.security = credentials_->For(kObserverRole);
    return wire::MakeCycloneConfig(p);
  }

  /// The Cyclone XML of the process of `role`.
  std::string XmlFor(const std::string& role) const {
    wire::CycloneConfigParams p = cyclone_;
    if (multi_host_) {
      p.interface_address =
          config_.hosts.machines.at(static_cast<std::size_t>(ProcessHost(config_, role))).address;
    }
    if (credentials_) p.security = credentials_->For(role);
    return wire::MakeCycloneConfig(p);
  }

 private:
  const core::config::RunConfig& config_;
  const bool multi_host_;
  const IsolationOutcome isolation_;
  wire::DomainClaim claim_;
  const std::vector<wire::ProcessGrant> grants_;
  wire::CycloneConfigParams cyclone_;
  std::optional<RunCredentials> credentials_;
  double security_setup_s_{0.0};
};

// Phase: the world, agent and learner processes of the launch plan, under the supervisor.
void LaunchProcesses(const RunJob& job, const std::filesystem::path& bin_dir,
                     const RunNetwork& network, std::uint64_t run_id, std::int64_t launch_ns,
                     Supervisor* supervisor) {
  LaunchParams params;
  params.bin_dir = bin_dir;
  params.out_dir = job.out_dir;
  params.config_yaml = job.out_dir / "config.yaml";
  params.domain_id = network.DomainId();
  params.run_id = run_id;
  params.launch_unix_ns = launch_ns;
  for (const wire::ProcessGrant& g : network.Grants()) {
    if (g.role != "orchestrator") params.cyclone_xml[g.role] = network.XmlFor(g.role);
  }
  params.first_episode = job.first_episode;
  params.resume = job.resume;
  if (job.eval) params.serve_checkpoint = job.checkpoint_file;
  for (ProcessSpec& spec : MakeLaunchPlan(job.config, params)) supervisor->Spawn(std::move(spec));
}

// How the watch over a running run ended.
struct WatchOutcome {
  bool interrupted{false};  ///< SIGINT or SIGTERM: STOP was sent
  bool lost{false};         ///< a process the run cannot go on without is down for good
  std::string failure;      ///< when lost: which process and why, in words (printed already)
  int hung_killed{0};
};

// Phase: until the world is down for good (a pending restart is not an end), a signal, or a
// process the run cannot lose: restarts, the progress line and the hung-agent watch.
WatchOutcome WatchRun(const core::config::RunConfig& config, const std::filesystem::path& out_dir,
                      const OrchestratorEndpoints& ep, std::uint64_t run_id,
                      const SignalWatch& signals, Supervisor& supervisor, ProgressLine& progress,
                      LiveView* live) {
  const wire::RunShape shape = wire::MakeRunShape(config);
  WatchOutcome outcome;
  ProgressState state;
  for (;;) {
    if (const int sig = signals.Pending(); sig != 0) {
      // STOP first: the world ends the episode loop, writes its files and exits; only then, or
      // after the grace period, SIGTERM and SIGKILL for whatever still runs.
      progress.Finish();
      std::cerr << "swarm: signal " << sig << ", stopping the run\n";
      SendControl(ep, run_id, swarm_wire_kControlStop, config);
      outcome.interrupted = true;
      return outcome;
    }
    supervisor.Poll(/*allow_restart=*/true);
    const ChildState world = supervisor.State(kWorldIndex);
    if (world == ChildState::kExited || world == ChildState::kCrashed) return outcome;
    if (const std::optional<int> lost = supervisor.Unrecoverable()) {
      progress.Finish();
      outcome.failure = supervisor.Name(*lost) + " " + supervisor.GiveUpReason(*lost);
      std::cerr << "swarm: " << outcome.failure << ", ending the run; see "
                << supervisor.LogFile(*lost).string() << "\n";
      SendControl(ep, run_id, swarm_wire_kControlStop, config);
      supervisor.TerminateAll(std::chrono::milliseconds(2000));
      outcome.lost = true;
      return outcome;
    }
    UpdateProgress(ep, run_id, &state, shape, live);
    outcome.hung_killed += KillHungAgents(config, out_dir, supervisor, &state.watch);
    progress.Update(state.episode, state.ticks_before_episode + state.last_tick, state.collisions);
    std::this_thread::sleep_for(kWatchPeriod);
  }
}

// Phase: STOP for every process, a grace period to end, and the exit checks of every process
// (run_end_check.hpp). An interrupted learning run waits for the final checkpoint as long as a
// finished one.
RunEndCheck StopAndCheckExits(const RunJob& job, const OrchestratorEndpoints& ep,
                              std::uint64_t run_id, bool interrupted, Supervisor& supervisor) {
  const int learner = LearnerIndex(job.config);
  // Agents leave on the world's run-end sample; STOP catches any that missed it, and tells the
  // learner to write its last checkpoint (also after a signal: a --resume continues from it). The
  // learner may still be training on the last episode.
  SendControl(ep, run_id, swarm_wire_kControlStop, job.config);
  RunEndContext end{.world_index = kWorldIndex,
                    .learner_index = learner,
                    .learner_trains = learner >= 0 && !job.eval,
                    .interrupted = interrupted,
                    .outlived_grace = {},
                    .grace = std::chrono::milliseconds(learner >= 0 ? 60000 : 5000),
                    .out_dir = job.out_dir,
                    .run_id = run_id};
  if (!supervisor.WaitAll(end.grace)) {
    end.outlived_grace = supervisor.Running();
    supervisor.TerminateAll(std::chrono::milliseconds(2000));
  }
  RunEndCheck check = CheckRunEnd(supervisor, end);
  for (const std::string& note : check.notes) std::cerr << "swarm: note: " << note << "\n";
  for (const std::string& failure : check.failures) std::cerr << "swarm: " << failure << "\n";
  return check;
}

// Phase: the world's and the learner's figures, the supervisor's counts and the DDS figures.
RunReport CollectReport(const RunJob& job, const RunNetwork& network,
                        const Supervisor& supervisor, const WatchOutcome& watch,
                        const RunEndCheck& end, Clock::time_point started) {
  const std::filesystem::path stats_path = job.out_dir / "logs" / "world_stats.json";
  RunReport r;
  r.interrupted = watch.interrupted;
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
  if (const int learner = LearnerIndex(job.config); learner >= 0) {
    r.learner_restarts = supervisor.RestartsOf(learner);
    r.learner = end.learner;
  }
  DdsFigures dds;
  dds.network_isolation = network.Isolation().detail;
  if (network.Credentials()) {
    dds.security = "on: per-run CA, one identity per process, signed permissions; "
                   "discovery, liveliness, submessages and payloads encrypted (AES-GCM)";
    dds.security_setup_seconds = network.SecuritySetupSeconds();
    dds.security_handshake_failures = CountHandshakeFailures(job.out_dir / "logs");
  }
  dds.domain_id = network.DomainId();
  dds.discovery_seconds = stats.discovery_seconds;
  dds.tick_latency_p50_us = stats.tick_latency_p50_us;
  dds.tick_latency_p99_us = stats.tick_latency_p99_us;
  dds.tick_latency_max_us = stats.tick_latency_max_us;
  dds.held_commands = stats.held_commands;
  dds.missed_neighbour_states = stats.missed_neighbour_states;
  dds.unresponsive_events = stats.unresponsive_events;
  dds.dropped_samples = stats.dropped_samples;
  dds.dropped_by_reason = stats.dropped_by_reason;
  dds.world_state_resends = stats.world_state_resends;
  dds.safe_hold_robots = stats.unresponsive_at_end;
  dds.hung_agents_killed = watch.hung_killed;
  dds.mode = stats.mode;
  dds.peak_world_state_readers = stats.peak_world_state_readers;
  dds.peak_command_writers = stats.peak_command_writers;
  r.dds = dds;
  return r;
}

}  // namespace

DdsRunOutcome RunOverDds(const RunJob& job, const std::filesystem::path& bin_dir,
                         const SignalWatch& signals, LiveView* live) {
  const auto started = Clock::now();
  const std::int64_t launch_ns = UnixNowNs();
  const std::uint64_t run_id = MakeRunId(launch_ns);
  const RunNetwork network(job);
  OrchestratorEndpoints ep(network.DomainId(), network.XmlFor("orchestrator"), live != nullptr);
  // Before any child exists: the run's processes obey this writer only (idl/provenance.hpp).
  wire::DeclareIdentity(wire::IdentityFile(job.out_dir / "logs" / "identities", "run_control"),
                        ep.run_control.get());
  // START is transient-local: processes that match later still receive it.
  SendControl(ep, run_id, swarm_wire_kControlStart, job.config);
  const ObserverFile observe(
      job.out_dir,
      ObserverInfo{getpid(), "dds", live ? live->Url() : "",
                   ObservedDds{network.DomainId(),
                               network.Isolation().isolated
                                   ? "/proc/" + std::to_string(getpid()) + "/ns/net"
                                   : "",
                               run_id, core::config::RobotCount(job.config.scenario),
                               network.Credentials().has_value(), network.ObserverXml()}});
  Supervisor supervisor;
  LaunchProcesses(job, bin_dir, network, run_id, launch_ns, &supervisor);

  DdsRunOutcome outcome;
  ProgressLine progress(job.progress, job.config.run.episodes);
  const WatchOutcome watch =
      WatchRun(job.config, job.out_dir, ep, run_id, signals, supervisor, progress, live);
  if (live) live->MarkEnded();
  if (watch.lost) {
    outcome.exit_code = 1;
    outcome.failure = watch.failure;
    return outcome;
  }
  progress.Finish();
  const RunEndCheck end = StopAndCheckExits(job, ep, run_id, watch.interrupted, supervisor);
  if (end.exit_code != 0) {
    outcome.exit_code = end.exit_code;
    outcome.failure = end.failures.front();
    return outcome;
  }
  if (watch.interrupted) outcome.exit_code = 130;
  outcome.report = CollectReport(job, network, supervisor, watch, end, started);
  return outcome;
}

}  // namespace swarm::orchestrator
