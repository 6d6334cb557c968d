#include "world_sim/world_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "idl/entities.hpp"
#include "idl/formation_convert.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/resend_clock.hpp"
#include "idl/run_shape.hpp"
#include "idl/files/run_stats.hpp"
#include "core/math/log_histogram.hpp"
#include "world_sim/result_files.hpp"
#include "world_sim/run_recorder.hpp"
#include "world_sim/world.hpp"

namespace swarm::world_sim {

namespace {

using Clock = std::chrono::steady_clock;
namespace cf = core::formation;

// The world's endpoints: one writer, two readers (see world_node.hpp).
struct WorldEndpoints {
  WorldEndpoints(int domain_id, int robots)
      : participant(domain_id),
        world_state_topic(wire::WorldStateTopic(participant)),
        command_topic(wire::CommandTopic(participant)),
        run_control_topic(wire::RunControlTopic(participant)),
        publisher(participant, {}),
        subscriber(participant, {}),
        command_subscriber(participant, wire::RobotPartitions(robots)),
        world_state(publisher, world_state_topic, wire::WorldStateQos()),
        commands(command_subscriber, command_topic, wire::CommandQos()),
        run_control(subscriber, run_control_topic, wire::RunControlQos()),
        waitset(participant) {
    waitset.AttachReader(commands.get());
    waitset.AttachReader(run_control.get());
  }
  wire::Participant participant;
  wire::Topic<swarm_wire_WorldState> world_state_topic;
  wire::Topic<swarm_wire_Command> command_topic;
  wire::Topic<swarm_wire_RunControl> run_control_topic;
  wire::Publisher publisher;
  wire::Subscriber subscriber;
  wire::Subscriber command_subscriber;  // every robot's partition
  wire::Writer<swarm_wire_WorldState> world_state;
  wire::Reader<swarm_wire_Command> commands;
  wire::Reader<swarm_wire_RunControl> run_control;
  wire::WaitSet waitset;
};

// Commands of the tick in progress, plus the readiness announcements and run control.
class Inbox {
 public:
  Inbox(wire::RunShape shape, std::uint64_t run_id, const std::filesystem::path& identities)
      : shape_(std::move(shape)),
        run_id_(run_id),
        ready_(shape_.robots, false),
        pending_(shape_.robots),
        owners_(identities, "command", shape_.robots) {}

  void Expect(int episode, int tick) {
    episode_ = episode;
    tick_ = tick;
    for (auto& p : pending_) p.reset();
    heard_.assign(pending_.size(), false);
    received_ = 0;
  }

  // Takes the commands that arrived: well formed (idl/run_shape.hpp), robot i's from agent i's
  // writer only (idl/provenance.hpp).
  void Drain(const WorldEndpoints& ep) {
    ep.commands.TakeAllWithInfo([&](const swarm_wire_Command& m, const dds_sample_info_t& info) {
      if (m.run_id != run_id_) return;
      wire::Checked<cf::Command> command = wire::FromWire(m, shape_);
      if (!command.ok()) {
        drops_.Drop(command.rejection());
        return;
      }
      if (!owners_.Accept(ep.commands.get(), m.robot_id, info.publication_handle)) {
        drops_.DropForeign(wire::RobotRole("command", static_cast<int>(m.robot_id)));
        return;
      }
      dropped_by_agents_ += wire::DropsOf(m);
      // Any sample of a robot shows its agent is alive (liveness in world_node.hpp).
      if (m.robot_id < heard_.size()) heard_[m.robot_id] = true;
      if (m.tick < 0) {
        ready_[m.robot_id] = true;
        return;
      }
      // Anything not for the current tick is late (its tick already timed out): drop it.
      if (m.episode != episode_ || m.tick != tick_ || pending_[m.robot_id]) return;
      pending_[m.robot_id] = std::move(command.value());
      ++received_;
    });
  }

  /// Samples refused here (malformed, foreign) and reported refused by the agents, by reason.
  runfiles::DropCounts Drops() const {
    runfiles::DropCounts drops = drops_.Counts();
    drops += dropped_by_agents_;
    return drops;
  }

  bool AllReady() const { return NotReady().empty(); }
  std::vector<int> NotReady() const {
    std::vector<int> missing;
    for (std::size_t i = 0; i < ready_.size(); ++i) {
      if (!ready_[i]) missing.push_back(static_cast<int>(i));
    }
    return missing;
  }
  /// Every robot the barrier waits for (live[i]) has its command for the current tick.
  bool AllReceived(const std::vector<bool>& live) const {
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      if (live[i] && !pending_[i]) return false;
    }
    return true;
  }
  bool Received(int robot) const { return pending_[static_cast<std::size_t>(robot)].has_value(); }
  /// Robot `robot` sent anything (a late command, a readiness announcement) since Expect().
  bool Heard(int robot) const { return heard_[static_cast<std::size_t>(robot)]; }

  // Received commands in robot id order (World::Step accepts any order; id order keeps it
  // identical to the in-process runner anyway).
  std::vector<cf::Command> Commands() const {
    std::vector<cf::Command> out;
    out.reserve(received_);
    for (const auto& p : pending_) {
      if (p) out.push_back(*p);
    }
    return out;
  }

 private:
  wire::RunShape shape_;
  std::uint64_t run_id_;
  std::vector<bool> ready_;
  std::vector<std::optional<cf::Command>> pending_;
  std::vector<bool> heard_;
  wire::TrustedRobotWriters owners_;  ///< robot i's commands: agent i's writer only
  wire::SampleDrops drops_{"world", "command"};
  runfiles::DropCounts dropped_by_agents_;
  int episode_{-1};
  int tick_{-1};
  int received_{0};
};

double SecondsSinceLaunch(std::int64_t launch_unix_ns) {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const std::int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now).count();
  return static_cast<double>(now_ns - launch_unix_ns) * 1e-9;
}

std::string JoinIds(const std::vector<int>& ids) {
  std::string s;
  for (int id : ids) {
    if (!s.empty()) s += ',';
    s += std::to_string(id);
  }
  return s;
}

// Readiness barrier (world_node.hpp). Returns false on timeout or stop.
bool AwaitReadiness(WorldEndpoints& ep, Inbox& inbox, wire::RunControlWatch& control, int robots,
                    const core::config::RunConfig& config, bool need_announcements) {
  const core::config::RuntimeConfig& runtime = config.runtime;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(runtime.discovery_timeout_s));
  const auto n = static_cast<std::uint32_t>(robots);
  // One world_state reader per agent process (robot_agent/agent_host_node.hpp) and the
  // orchestrator's monitor.
  const auto readers =
      static_cast<std::uint32_t>(core::config::AgentProcessCount(robots, config.deployment)) + 1;
  for (;;) {
    inbox.Drain(ep);
    if (control.StopReceived()) return false;
    // Matched counts are polled: status changes do not wake a read-condition waitset.
    if (control.Started() && (inbox.AllReady() || !need_announcements) &&
        ep.world_state.Matched() >= readers &&
        ep.commands.Matched() >= n) {
      return true;
    }
    if (Clock::now() >= deadline) {
      spdlog::error(
          "discovery timeout after {} s: world_state readers matched {}/{}, command writers "
          "matched {}/{}, robots not ready: [{}], run_control START {}",
          runtime.discovery_timeout_s, ep.world_state.Matched(), readers, ep.commands.Matched(), n,
          JoinIds(inbox.NotReady()), control.Started() ? "received" : "missing");
      return false;
    }
    ep.waitset.Wait(std::chrono::milliseconds(20));
  }
}

}  // namespace

// The liveness rule of world_node.hpp: misses in a row before the barrier stops waiting.
constexpr int kMissesBeforeUnresponsive = 2;

int RunWorldNode(const core::config::RunConfig& config, const WorldNodeOptions& options) {
  const std::int64_t launch_ns = options.launch_unix_ns != 0
                                     ? options.launch_unix_ns
                                     : std::chrono::duration_cast<std::chrono::nanoseconds>(
                                           std::chrono::system_clock::now().time_since_epoch())
                                           .count();
  const std::filesystem::path stats_path = options.out_dir / "logs" / "world_stats.json";
  std::filesystem::create_directories(options.out_dir / "logs");
  // A restarted world continues at the first episode that is not in episodes.csv, with the
  // counters of the world that died (result_files.hpp).
  runfiles::WorldRunStats stats;
  int first_episode = options.first_episode;
  bool append = options.append;
  if (options.recover) {
    first_episode = NextEpisodeOnDisk(options.out_dir, options.first_episode);
    TruncateResults(options.out_dir, first_episode);
    if (std::filesystem::exists(stats_path)) {
      stats = runfiles::ReadWorldRunStats(stats_path);
      ++stats.world_starts;
    }
    append = true;
    spdlog::warn("world: recovering: continuing at episode {} (world start {})", first_episode,
                 stats.world_starts);
  }
  World world(config.scenario, config.run.seed, options.run_id);
  const int robots = world.Layout().robot_count;
  WorldEndpoints ep(options.domain_id, robots);
  wire::DeclareIdentity(wire::IdentityFile(options.identities, "world_state"),
                        ep.world_state.get());
  Inbox inbox(wire::MakeRunShape(config), options.run_id, options.identities);
  wire::RunControlWatch control(ep.run_control, options.run_id, options.identities);
  spdlog::info("world: domain {}, run {}, {} robots, waiting for readiness", options.domain_id,
               options.run_id, robots);
  // The agents announced themselves to the world that died; a restarted one needs the matches.
  if (!AwaitReadiness(ep, inbox, control, robots, config,
                      /*need_announcements=*/!options.recover)) {
    return control.StopReceived() ? 4 : 3;
  }
  if (!options.recover) stats.discovery_seconds = SecondsSinceLaunch(launch_ns);
  spdlog::info("world: all {} agents matched and ready after {:.3f} s", robots,
               SecondsSinceLaunch(launch_ns));

  const bool realtime = config.runtime.mode == core::config::RuntimeMode::kRealtime;
  stats.mode = realtime ? "realtime" : "lockstep";
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / config.runtime.tick_hz));
  const auto command_timeout = std::chrono::milliseconds(config.runtime.command_timeout_ms);
  const bool sync_learning = core::config::IsLearned(config.run.policy) &&
                             config.learning.mode == core::config::LearningMode::kSync;
  const auto model_timeout = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(config.learning.sync_timeout_s));
  const auto discovery_timeout = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(config.runtime.discovery_timeout_s));

  const auto note_matches = [&ep, &stats] {
    stats.peak_world_state_readers =
        std::max(stats.peak_world_state_readers, ep.world_state.Matched());
    stats.peak_command_writers = std::max(stats.peak_command_writers, ep.commands.Matched());
  };
  note_matches();
  RecorderFiles files{options.out_dir / "trajectories.csv", options.out_dir / "episodes.csv",
                      append};
  if (core::config::IsLearned(config.run.policy)) {
    files.decisions = options.out_dir / "decisions.csv";
  }
  RunRecorder recorder(config.scenario, files);
  CsvAppender episode_times(options.out_dir / "logs" / "episode_times.csv", kEpisodeTimesHeader,
                            append);
  core::math::LogHistogram latency_us(1.0, 1e9, 50);
  if (!stats.latency_histogram_us.empty()) latency_us.Restore(stats.latency_histogram_us);
  // Liveness: misses[i] ticks in a row without robot i's command; live robots are waited for.
  std::vector<int> misses(static_cast<std::size_t>(robots), 0);
  std::vector<bool> live(static_cast<std::size_t>(robots), true);
  wire::WorldStateMessage msg;
  const double loop_seconds_before = stats.loop_seconds;
  const runfiles::DropCounts dropped_before = stats.dropped_by_reason;
  std::int64_t ticks = 0;
  const auto loop_start = Clock::now();
  // The whole-run counters as of now (this world start added to what earlier ones left).
  const auto update_counters = [&] {
    stats.loop_seconds =
        loop_seconds_before + std::chrono::duration<double>(Clock::now() - loop_start).count();
    stats.latency_histogram_us = latency_us.Counts();
    stats.dropped_by_reason = dropped_before;
    stats.dropped_by_reason += inbox.Drops();
    stats.dropped_by_reason[runfiles::DropReason::kForeign] += control.Refused();
    stats.dropped_samples = stats.dropped_by_reason.Total();
  };
  auto next_tick = loop_start;
  wire::ResendClock resend_clock;
  bool stopped = false;
  for (int episode = first_episode; episode < config.run.episodes && !stopped; ++episode) {
    world.ResetEpisode(episode);
    recorder.Record(world.Snapshot());
    while (!world.EpisodeDone()) {
      const cf::WorldSnapshot& snapshot = world.Snapshot();
      inbox.Expect(snapshot.episode, snapshot.tick);
      msg.Fill(snapshot, swarm_wire_kPhaseTick);
      for (int i = 0; i < robots; ++i) {
        if (!live[static_cast<std::size_t>(i)]) msg.MarkHeld(i);
      }
      const auto published = Clock::now();
      ep.world_state.Write(msg.msg());
      next_tick = realtime ? next_tick + period : published;
      // A recovered world's first tick waits for every agent as long as discovery may take (they
      // match the new world first; idl/provenance.hpp names it to them).
      const bool first_after_recovery = options.recover && ticks == 0;
      const auto wait = first_after_recovery ? discovery_timeout
                        : sync_learning && snapshot.tick == 0 ? model_timeout
                                                              : command_timeout;
      const auto deadline = realtime && !first_after_recovery ? next_tick : published + wait;
      auto resend_at = published + resend_clock.Interval();
      for (;;) {
        inbox.Drain(ep);
        if (inbox.AllReceived(live) || control.StopReceived()) break;
        const auto now = Clock::now();
        if (now >= deadline) break;
        if (now >= resend_at) {
          ep.world_state.Write(msg.msg());
          ++stats.world_state_resends;
          resend_at = now + resend_clock.Interval();
        }
        ep.waitset.Wait(std::min(deadline, resend_at) - now);
      }
      // Tick 0 may wait for a model, a recovered world's first tick for discovery.
      if (snapshot.tick > 0 && !first_after_recovery) resend_clock.Observe(Clock::now() - published);
      const double latency =
          std::chrono::duration<double, std::micro>(Clock::now() - published).count();
      latency_us.Add(latency);
      stats.tick_latency_max_us = std::max(stats.tick_latency_max_us, latency);
      if (control.StopReceived()) {
        stopped = true;
        break;
      }
      const std::vector<cf::Command> commands = inbox.Commands();
      for (const cf::Command& c : commands) stats.missed_neighbour_states += c.missing_neighbours;
      recorder.RecordCommands(commands);
      const StepReport report = world.Step(commands);
      stats.held_commands += static_cast<std::uint64_t>(report.held_commands);
      ++ticks;
      for (int i = 0; i < robots; ++i) {
        const auto u = static_cast<std::size_t>(i);
        misses[u] = inbox.Received(i) || inbox.Heard(i) ? 0 : misses[u] + 1;
        const bool now_live = misses[u] < kMissesBeforeUnresponsive;
        if (live[u] && !now_live) {
          ++stats.unresponsive_events;
          spdlog::warn("world: robot {} is not answering ({} ticks); safe hold, not waited for",
                       i, misses[u]);
        } else if (!live[u] && now_live) {
          spdlog::info("world: robot {} answers again", i);
        }
        live[u] = now_live;
      }
      if (realtime) std::this_thread::sleep_until(next_tick);
      recorder.Record(world.Snapshot());
    }
    if (stopped) break;
    note_matches();
    // The final snapshot of an episode needs no commands; it goes out for the monitors.
    msg.Fill(world.Snapshot(), swarm_wire_kPhaseTick);
    ep.world_state.Write(msg.msg());
    // Streamed and flushed episode by episode: the episode's rows, its time, then the counters.
    update_counters();
    episode_times.Append(EpisodeTimeRow(episode, stats.loop_seconds) + '\n');
    runfiles::WriteWorldRunStats(stats, stats_path);
  }
  // An episode cut short by STOP is dropped: the files hold finished episodes only.
  update_counters();

  msg.Fill(world.Snapshot(), swarm_wire_kPhaseRunEnd);
  ep.world_state.Write(msg.msg());
  ep.world_state.WaitForAcks(std::chrono::seconds(2));

  stats.metrics = core::formation::Aggregate(ReadEpisodesCsv(options.out_dir / "episodes.csv"));
  stats.ticks_per_second = stats.loop_seconds > 0.0
                               ? static_cast<double>(stats.metrics.ticks) / stats.loop_seconds
                               : 0.0;
  stats.tick_latency_p50_us = latency_us.Quantile(0.5);
  stats.tick_latency_p99_us = latency_us.Quantile(0.99);
  stats.unresponsive_at_end.clear();
  for (int i = 0; i < robots; ++i) {
    if (!live[static_cast<std::size_t>(i)]) stats.unresponsive_at_end.push_back(i);
  }
  runfiles::WriteWorldRunStats(stats, stats_path);
  spdlog::info(
      "world: {} episodes, {} ticks in {:.3f} s ({:.0f} ticks/s), latency p50 {:.0f} us "
      "p99 {:.0f} us, {} held commands, {} missed neighbour states, {} ticks this start",
      stats.metrics.episodes, stats.metrics.ticks, stats.loop_seconds, stats.ticks_per_second,
      stats.tick_latency_p50_us, stats.tick_latency_p99_us, stats.held_commands,
      stats.missed_neighbour_states, ticks);
  return stopped ? 4 : 0;
}

}  // namespace swarm::world_sim
