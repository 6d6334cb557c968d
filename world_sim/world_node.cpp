#include "world_sim/world_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "idl/entities.hpp"
#include "idl/formation_convert.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/readiness.hpp"
#include "idl/realtime_clock.hpp"
#include "idl/run_shape.hpp"
#include "idl/tick_barrier.hpp"
#include "idl/files/run_stats.hpp"
#include "core/math/log_histogram.hpp"
#include "world_sim/command_deadline.hpp"
#include "world_sim/result_files.hpp"
#include "world_sim/run_recorder.hpp"
#include "world_sim/world.hpp"
#include "world_sim/world_state_writers_node.hpp"

namespace swarm::world_sim {

namespace {

using Clock = std::chrono::steady_clock;
namespace cf = core::formation;

// The world's endpoints: the world_state writers (world_state_writers_node.hpp), two readers
// (see world_node.hpp).
struct WorldEndpoints {
  WorldEndpoints(int domain_id, const core::config::RunConfig& config,
                 const cf::ScenarioLayout& layout, const std::filesystem::path& identities)
      : participant(domain_id),
        world_state_topic(wire::WorldStateTopic(participant)),
        command_topic(wire::CommandTopic(participant)),
        run_control_topic(wire::RunControlTopic(participant)),
        publisher(participant, {}),
        subscriber(participant, {}),
        command_subscriber(participant, wire::RobotPartitions(layout.robot_count)),
        world_state(participant, publisher, world_state_topic, config, layout, identities),
        commands(command_subscriber, command_topic, wire::CommandQos()),
        run_control(subscriber, run_control_topic, wire::RunControlReaderQos()),
        waitset(participant),
        wake(participant),
        tick_waitset(participant) {
    waitset.AttachReader(commands.get());
    waitset.AttachReader(run_control.get());
    tick_waitset.AttachGuard(wake);
    tick_waitset.AttachReader(run_control.get());
  }
  wire::Participant participant;
  wire::Topic<swarm_wire_WorldState> world_state_topic;
  wire::Topic<swarm_wire_CommandBatch> command_topic;
  wire::Topic<swarm_wire_RunControl> run_control_topic;
  wire::Publisher publisher;
  wire::Subscriber subscriber;
  wire::Subscriber command_subscriber;  // every robot's partition
  WorldStateWriters world_state;
  wire::Reader<swarm_wire_CommandBatch> commands;
  wire::Reader<swarm_wire_RunControl> run_control;
  wire::WaitSet waitset;         // readiness: commands, run_control
  wire::GuardCondition wake;     // raised by the command listener (world_node.hpp, "Waking")
  wire::WaitSet tick_waitset;    // ticking: the wake guard, run_control
};

// Commands of the tick in progress, plus the readiness announcements and run control.
class Inbox {
 public:
  Inbox(wire::RunShape shape, std::uint64_t run_id, const std::filesystem::path& identities,
        const std::vector<core::config::RobotRange>& processes)
      : shape_(std::move(shape)),
        run_id_(run_id),
        ready_(shape_.robots, false),
        pending_(shape_.robots),
        owners_(identities, processes) {}

  void Expect(int episode, int tick) {
    episode_ = episode;
    tick_ = tick;
    for (auto& p : pending_) p.reset();
    heard_.assign(pending_.size(), false);
    received_ = 0;
  }

  // Takes the command batches that arrived (one per agent process and tick): well formed
  // (idl/run_shape.hpp), from the writer of the process whose first robot is the batch's key,
  // naming its robots only (idl/provenance.hpp, TrustedCommandWriters).
  void Drain(const WorldEndpoints& ep) {
    ep.commands.TakeAllWithInfo([&](const swarm_wire_CommandBatch& m,
                                    const dds_sample_info_t& info) {
      if (m.run_id != run_id_) return;
      wire::Checked<wire::CommandBatch> batch = wire::FromWire(m, shape_);
      if (!batch.ok()) {
        drops_.Drop(batch.rejection());
        return;
      }
      if (std::optional<wire::Rejection> refused =
              owners_.Check(ep.commands.get(), batch.value(), info.publication_handle)) {
        drops_.Drop(*refused);
        return;
      }
      Take(std::move(batch.value()));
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
  // An accepted batch: every robot it names is heard from; a readiness announcement makes them
  // ready, a command of the current tick is kept (the first one of each robot).
  void Take(wire::CommandBatch batch) {
    dropped_by_agents_ += batch.drops;
    for (cf::Command& c : batch.commands) {
      const auto robot = static_cast<std::size_t>(c.robot_id);
      // Any sample of a robot shows its agent is alive (liveness in world_node.hpp); before the
      // first tick nothing is heard yet.
      if (robot < heard_.size()) heard_[robot] = true;
      if (batch.tick < 0) {
        ready_[robot] = true;
        continue;
      }
      // Anything not for the current tick is late (its tick already timed out): drop it.
      if (batch.episode != episode_ || batch.tick != tick_ || pending_[robot]) continue;
      pending_[robot] = std::move(c);
      ++received_;
    }
  }

  wire::RunShape shape_;
  std::uint64_t run_id_;
  std::vector<bool> ready_;
  std::vector<std::optional<cf::Command>> pending_;
  std::vector<bool> heard_;
  wire::TrustedCommandWriters owners_;  ///< robot i's commands: its agent process's writer only
  wire::SampleDrops drops_{"world", "command"};
  runfiles::DropCounts dropped_by_agents_;
  int episode_{-1};
  int tick_{-1};
  int received_{0};
};

std::int64_t UnixNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

double SecondsSinceLaunch(std::int64_t launch_unix_ns) {
  return static_cast<double>(UnixNowNs() - launch_unix_ns) * 1e-9;
}

Clock::duration Seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

std::string JoinIds(const std::vector<int>& ids) {
  std::string s;
  for (int id : ids) {
    if (!s.empty()) s += ',';
    s += std::to_string(id);
  }
  return s;
}

// The liveness rule of world_node.hpp: misses in a row before the barrier stops waiting.
constexpr int kMissesBeforeUnresponsive = 2;

// The readiness barrier of world_node.hpp, as idl/readiness.hpp checks it.
struct ReadinessCheck {
  WorldEndpoints& ep;
  Inbox& inbox;
  wire::RunControlWatch& control;
  std::uint32_t whole_readers;  // of the whole snapshot: every agent process's when the run is
                                // not sharded (the monitor reads the progress view)
  std::uint32_t writers;  // one command writer per agent process
  bool need_announcements;

  wire::Readiness Check() {
    inbox.Drain(ep);
    if (control.StopReceived()) return wire::Readiness::kStopped;
    const bool ready = control.Started() && (inbox.AllReady() || !need_announcements) &&
                       ep.world_state.Matched(whole_readers) && ep.commands.Matched() >= writers;
    return ready ? wire::Readiness::kReady : wire::Readiness::kWaiting;
  }
  void Block(Clock::duration d) { ep.waitset.Wait(d); }
  Clock::time_point Now() const { return Clock::now(); }
};

// The world's side of the tick barrier (idl/tick_barrier.hpp): command(k) of every live robot,
// world_state(k) written again while one is missing; STOP ends the wait too. The loop holds
// `lock` (the inbox's mutex) except while it blocks; the command listener takes the commands
// meanwhile and raises the wake guard once they are all in ("Waking" in world_node.hpp).
struct CommandWait {
  WorldEndpoints& ep;
  Inbox& inbox;
  wire::RunControlWatch& control;
  const std::vector<bool>& live;
  std::unique_lock<std::mutex>& lock;

  bool Collect() {
    inbox.Drain(ep);
    return inbox.AllReceived(live) || control.StopReceived();
  }
  void Resend() { ep.world_state.Write(); }
  void Block(Clock::duration d) {
    lock.unlock();
    ep.tick_waitset.Wait(d);
    ep.wake.Reset();  // what raised it is taken by the Collect that follows
    lock.lock();
  }
  Clock::time_point Now() const { return Clock::now(); }
};

// One world process's run, in the phases RunWorldNode calls in order: Recover (in the
// constructor), AwaitReadiness, OpenResults, then per episode PlayEpisode (per tick:
// PublishTick, AwaitCommands, StepTick, PaceRealtime) and CommitEpisode, and Finish.
class WorldRun {
 public:
  WorldRun(const core::config::RunConfig& config, const WorldNodeOptions& options)
      : config_(config),
        options_(options),
        launch_ns_(options.launch_unix_ns != 0 ? options.launch_unix_ns : UnixNowNs()),
        stats_path_(options.out_dir / "logs" / "world_stats.json"),
        first_episode_(Recover()),
        world_(config.scenario, config.run.seed, options.run_id),
        robots_(world_.Layout().robot_count),
        ep_(options.domain_id, config, world_.Layout(), options.identities),
        inbox_(wire::MakeRunShape(config), options.run_id, options.identities,
               core::config::AgentProcessRanges(robots_, config.deployment)),
        control_(ep_.run_control, options.run_id, options.identities),
        latency_us_(1.0, 1e9, 50),
        misses_(static_cast<std::size_t>(robots_), 0),
        live_(static_cast<std::size_t>(robots_), true),
        waits_{std::chrono::milliseconds(config.runtime.command_timeout_ms),
               Seconds(config.learning.sync_timeout_s),
               Seconds(config.runtime.discovery_timeout_s),
               config.runtime.mode == core::config::RuntimeMode::kRealtime,
               core::config::IsLearned(config.run.policy) &&
                   config.learning.mode == core::config::LearningMode::kSync} {
    if (!stats_.latency_histogram_us.empty()) latency_us_.Restore(stats_.latency_histogram_us);
    if (waits_.realtime) realtime_.emplace(Seconds(1.0 / config.runtime.tick_hz));
    stats_.mode = realtime_ ? "realtime" : "lockstep";
  }

  int FirstEpisode() const { return first_episode_; }

  // Phase: the readiness barrier of world_node.hpp. Returns the exit code when it fails.
  std::optional<int> AwaitReadiness() {
    spdlog::info("world: domain {}, run {}, {} robots, waiting for readiness", options_.domain_id,
                 options_.run_id, robots_);
    const auto processes =
        static_cast<std::uint32_t>(core::config::AgentProcessCount(robots_, config_.deployment));
    // Every agent process's reader, and the monitor's of the progress view.
    const auto readers = processes + 1;
    const auto whole_readers = ep_.world_state.Shards() > 0 ? 0 : processes;
    const auto writers = processes;
    // The agents announced themselves to the world that died; a restarted one needs the matches.
    ReadinessCheck check{ep_, inbox_, control_, whole_readers, writers,
                         /*need_announcements=*/!options_.recover};
    const wire::Readiness r =
        wire::AwaitReadiness(check, Clock::now() + Seconds(config_.runtime.discovery_timeout_s));
    if (r == wire::Readiness::kStopped) return 4;
    if (r == wire::Readiness::kTimedOut) {
      spdlog::error(
          "discovery timeout after {} s: world_state readers matched {}/{}, command writers "
          "matched {}/{}, robots not ready: [{}], run_control START {}",
          config_.runtime.discovery_timeout_s, ep_.world_state.MatchedReaders(), readers,
          ep_.commands.Matched(), writers, JoinIds(inbox_.NotReady()),
          control_.Started() ? "received" : "missing");
      return 3;
    }
    if (!options_.recover) stats_.discovery_seconds = SecondsSinceLaunch(launch_ns_);
    spdlog::info("world: all {} agents matched and ready after {:.3f} s", robots_,
                 SecondsSinceLaunch(launch_ns_));
    NoteMatches();
    return std::nullopt;
  }

  // Phase: the result files are opened (anew, or appended to by a resumed or recovered run)
  // once the run really starts, and the loop's clock starts.
  void OpenResults() {
    RecorderFiles files{options_.out_dir / "trajectories.csv", options_.out_dir / "episodes.csv",
                        append_};
    if (core::config::IsLearned(config_.run.policy)) {
      files.decisions = options_.out_dir / "decisions.csv";
    }
    recorder_.emplace(config_.scenario, files);
    episode_times_.emplace(options_.out_dir / "logs" / "episode_times.csv", kEpisodeTimesHeader,
                           append_);
    inbox_lock_.lock();
    command_listener_.emplace(ep_.commands.get(), &WorldRun::OnCommands, this);
    loop_start_ = Clock::now();
  }

  // Phase: one episode, tick by tick. Returns false when STOP cut it short.
  bool PlayEpisode(int episode) {
    world_.ResetEpisode(episode);
    recorder_->Record(world_.Snapshot());
    while (!world_.EpisodeDone()) {
      const Clock::time_point published = PublishTick();
      AwaitCommands(published);
      if (control_.StopReceived()) return false;
      StepTick();
      PaceRealtime();
      recorder_->Record(world_.Snapshot());
    }
    return true;
  }

  // Phase: an episode is over. Its final snapshot goes out for the monitors (it needs no
  // commands); its rows, its time and the counters are streamed and flushed.
  void CommitEpisode(int episode) {
    NoteMatches();
    ep_.world_state.Fill(world_.Snapshot(), swarm_wire_kPhaseTick);
    ep_.world_state.Write();
    UpdateCounters();
    episode_times_->Append(EpisodeTimeRow(episode, stats_.loop_seconds) + '\n');
    runfiles::WriteWorldRunStats(stats_, stats_path_);
  }

  // Phase: the run is over (done, or stopped: an episode cut short is dropped, the files hold
  // finished episodes only). Tells the agents, writes the whole-run figures, returns the code.
  int Finish(bool stopped) {
    command_listener_.reset();
    UpdateCounters();
    ep_.world_state.Fill(world_.Snapshot(), swarm_wire_kPhaseRunEnd);
    ep_.world_state.Write();
    ep_.world_state.WaitForAcks(std::chrono::seconds(2));
    stats_.metrics = cf::Aggregate(ReadEpisodesCsv(options_.out_dir / "episodes.csv"));
    stats_.ticks_per_second =
        stats_.loop_seconds > 0.0 ? static_cast<double>(stats_.metrics.ticks) / stats_.loop_seconds
                                  : 0.0;
    stats_.tick_latency_p50_us = latency_us_.Quantile(0.5);
    stats_.tick_latency_p99_us = latency_us_.Quantile(0.99);
    stats_.unresponsive_at_end.clear();
    for (int i = 0; i < robots_; ++i) {
      if (!live_[static_cast<std::size_t>(i)]) stats_.unresponsive_at_end.push_back(i);
    }
    runfiles::WriteWorldRunStats(stats_, stats_path_);
    if (realtime_) {
      spdlog::info("world: realtime: {} overruns (ticks that started half a period late or "
                   "more; the schedule restarted at each)",
                   realtime_->Overruns());
    }
    spdlog::info(
        "world: {} episodes, {} ticks in {:.3f} s ({:.0f} ticks/s), latency p50 {:.0f} us "
        "p99 {:.0f} us, {} held commands, {} missed neighbour states, {} ticks this start",
        stats_.metrics.episodes, stats_.metrics.ticks, stats_.loop_seconds,
        stats_.ticks_per_second, stats_.tick_latency_p50_us, stats_.tick_latency_p99_us,
        stats_.held_commands, stats_.missed_neighbour_states, ticks_);
    return stopped ? 4 : 0;
  }

 private:
  // Phase (constructor): a restarted world continues at the first episode that is not in
  // episodes.csv, with the counters of the world that died (result_files.hpp). Returns the
  // first episode to play.
  int Recover() {
    std::filesystem::create_directories(options_.out_dir / "logs");
    append_ = options_.append;
    if (!options_.recover) return options_.first_episode;
    const int first = NextEpisodeOnDisk(options_.out_dir, options_.first_episode);
    TruncateResults(options_.out_dir, first);
    if (std::filesystem::exists(stats_path_)) {
      stats_ = runfiles::ReadWorldRunStats(stats_path_);
      ++stats_.world_starts;
    }
    append_ = true;
    spdlog::warn("world: recovering: continuing at episode {} (world start {})", first,
                 stats_.world_starts);
    counters_before_ = stats_;
    return first;
  }

  // Tick phase: world_state(k) goes out, with the robots that are not answering flagged held.
  Clock::time_point PublishTick() {
    const cf::WorldSnapshot& snapshot = world_.Snapshot();
    inbox_.Expect(snapshot.episode, snapshot.tick);
    unresponsive_.clear();
    for (int i = 0; i < robots_; ++i) {
      if (!live_[static_cast<std::size_t>(i)]) unresponsive_.push_back(i);
    }
    ep_.world_state.Fill(snapshot, swarm_wire_kPhaseTick, unresponsive_);
    const Clock::time_point published = Clock::now();
    ep_.world_state.Write();
    return published;
  }

  // Tick phase: the barrier, until the deadline of world_sim/command_deadline.hpp or until
  // every live robot's command is in.
  void AwaitCommands(Clock::time_point published) {
    const int tick = world_.Snapshot().tick;
    const Clock::time_point slot = realtime_ ? realtime_->StartTick(published) : published;
    const bool first_after_recovery = options_.recover && ticks_ == 0;
    const Clock::time_point deadline =
        CommandDeadline(waits_, published, slot, tick, first_after_recovery);
    CommandWait wait{ep_, inbox_, control_, live_, inbox_lock_};
    ep_.wake.Reset();  // a raise of the tick before is stale: its commands were taken
    barrier_.Await(wait, deadline);
    const Clock::duration took = Clock::now() - published;
    // Tick 0 may wait for a model, a recovered world's first tick for discovery: not typical
    // ticks (they would stretch the resend interval).
    if (tick > 0 && !first_after_recovery) barrier_.Observe(took);
    const double latency = std::chrono::duration<double, std::micro>(took).count();
    latency_us_.Add(latency);
    stats_.tick_latency_max_us = std::max(stats_.tick_latency_max_us, latency);
  }

  // Tick phase: the step with the commands that came (in robot id order, as in process); a
  // missing one is held. Then the liveness rule of world_node.hpp.
  void StepTick() {
    const std::vector<cf::Command> commands = inbox_.Commands();
    for (const cf::Command& c : commands) stats_.missed_neighbour_states += c.missing_neighbours;
    recorder_->RecordCommands(commands);
    const StepReport report = world_.Step(commands);
    stats_.held_commands += static_cast<std::uint64_t>(report.held_commands);
    ++ticks_;
    for (int i = 0; i < robots_; ++i) {
      const auto u = static_cast<std::size_t>(i);
      misses_[u] = inbox_.Received(i) || inbox_.Heard(i) ? 0 : misses_[u] + 1;
      const bool now_live = misses_[u] < kMissesBeforeUnresponsive;
      if (live_[u] && !now_live) {
        ++stats_.unresponsive_events;
        spdlog::warn("world: robot {} is not answering ({} ticks); safe hold, not waited for", i,
                     misses_[u]);
      } else if (!live_[u] && now_live) {
        spdlog::info("world: robot {} answers again", i);
      }
      live_[u] = now_live;
    }
  }

  // The command listener's call (Cyclone's receive thread, world_node.hpp "Waking"): takes the
  // commands if the loop is blocked, and wakes it once every live robot's is in (or whenever it
  // cannot look: the loop then takes them).
  static void OnCommands(dds_entity_t /*reader*/, void* run) noexcept {
    static_cast<WorldRun*>(run)->TakeCommands();
  }
  void TakeCommands() noexcept {
    const std::unique_lock<std::mutex> lock(inbox_mutex_, std::try_to_lock);
    try {
      if (lock.owns_lock()) inbox_.Drain(ep_);
      if (!lock.owns_lock() || inbox_.AllReceived(live_)) ep_.wake.Set();
    } catch (...) {
      // A failed take: the loop's next Collect takes the same samples and reports the error.
      try {
        ep_.wake.Set();
      } catch (...) {  // the guard is gone: the loop still looks again at its deadline
      }
    }
  }

  // Tick phase: realtime mode sends the next tick at its slot, not before.
  void PaceRealtime() const {
    if (realtime_) std::this_thread::sleep_until(realtime_->Deadline());
  }

  void NoteMatches() {
    stats_.peak_world_state_readers =
        std::max(stats_.peak_world_state_readers, ep_.world_state.MatchedReaders());
    stats_.peak_command_writers = std::max(stats_.peak_command_writers, ep_.commands.Matched());
  }

  // The whole-run counters as of now: this world start's added to what earlier ones left.
  void UpdateCounters() {
    stats_.loop_seconds = counters_before_.loop_seconds +
                          std::chrono::duration<double>(Clock::now() - loop_start_).count();
    stats_.latency_histogram_us = latency_us_.Counts();
    stats_.dropped_by_reason = counters_before_.dropped_by_reason;
    stats_.dropped_by_reason += inbox_.Drops();
    stats_.dropped_by_reason[runfiles::DropReason::kForeign] += control_.Refused();
    stats_.dropped_samples = stats_.dropped_by_reason.Total();
    stats_.world_state_resends = counters_before_.world_state_resends + barrier_.Resends();
  }

  const core::config::RunConfig& config_;
  const WorldNodeOptions& options_;
  const std::int64_t launch_ns_;
  const std::filesystem::path stats_path_;
  runfiles::WorldRunStats stats_;            // whole run, kept across world starts
  runfiles::WorldRunStats counters_before_;  // what the worlds before this start counted
  bool append_{false};
  const int first_episode_;
  World world_;
  const int robots_;
  WorldEndpoints ep_;
  Inbox inbox_;
  wire::RunControlWatch control_;
  std::optional<RunRecorder> recorder_;  // from OpenResults()
  std::optional<CsvAppender> episode_times_;
  core::math::LogHistogram latency_us_;
  // Liveness: misses_[i] ticks in a row without robot i's command; live robots are waited for.
  std::vector<int> misses_;
  std::vector<bool> live_;
  std::vector<int> unresponsive_;  // the robots not live at this tick (PublishTick's scratch)
  wire::TickBarrier barrier_;
  std::optional<wire::RealtimeClock> realtime_;
  const CommandWaits waits_;
  Clock::time_point loop_start_;
  std::int64_t ticks_{0};  // ticks stepped by this world start
  // Ticking (OpenResults to Finish): the loop holds the inbox's mutex except while it blocks;
  // the command listener (declared last: removed first) takes commands in between.
  std::mutex inbox_mutex_;
  std::unique_lock<std::mutex> inbox_lock_{inbox_mutex_, std::defer_lock};
  std::optional<wire::DataListener> command_listener_;
};

}  // namespace

int RunWorldNode(const core::config::RunConfig& config, const WorldNodeOptions& options) {
  WorldRun run(config, options);
  if (const std::optional<int> failed = run.AwaitReadiness()) return *failed;
  run.OpenResults();
  bool stopped = false;
  for (int episode = run.FirstEpisode(); episode < config.run.episodes && !stopped; ++episode) {
    stopped = !run.PlayEpisode(episode);
    if (!stopped) run.CommitEpisode(episode);
  }
  return run.Finish(stopped);
}

}  // namespace swarm::world_sim
