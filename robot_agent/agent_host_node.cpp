#include "robot_agent/agent_host_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/formation/layout.hpp"
#include "core/formation/learning_setup.hpp"
#include "core/formation/world_shard.hpp"
#include "idl/cyclone_config.hpp"
#include "idl/entities.hpp"
#include "idl/formation_convert.hpp"
#include "idl/provenance.hpp"
#include "idl/run_shape.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/readiness.hpp"
#include "idl/files/agent_progress.hpp"
#include "idl/tick_barrier.hpp"
#include "idl/topic_names.hpp"
#include "idl/world_state_filter.hpp"
#include "robot_agent/learning_link_node.hpp"
#include "robot_agent/robot_link_node.hpp"

namespace swarm::robot_agent {

namespace {

using Clock = std::chrono::steady_clock;
namespace cf = core::formation;

Clock::duration Seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// The models a learned policy reads (transient-local: a late or restarted process gets the
// newest at once).
struct PolicyEndpoints {
  PolicyEndpoints(const wire::Participant& participant, const wire::Subscriber& subscriber)
      : topic(wire::PolicyTopic(participant)), reader(subscriber, topic, wire::PolicyReaderQos()) {}
  wire::Topic<swarm_wire_Policy> topic;
  wire::Reader<swarm_wire_Policy> reader;
};

// Partitions of the process's robots (its command writer writes in each: the world reads every
// robot's, and under DDS Security the process may write in its robots' only).
std::vector<std::string> HostedPartitions(HostedRobots hosted) {
  std::vector<std::string> out;
  for (int id = hosted.first; id < hosted.first + hosted.count; ++id) {
    out.push_back(wire::RobotPartition(id));
  }
  return out;
}

// The world_state a process reads (core/formation/world_shard.hpp): its shard when its robots'
// policy reads only that, else the whole snapshot.
std::optional<wire::WorldShardView> ShardOf(const core::config::RunConfig& config,
                                            const cf::ScenarioLayout& layout,
                                            HostedRobots hosted) {
  if (!cf::ShardsWorldState(config)) return std::nullopt;
  return wire::WorldShardView{&layout, hosted.first,
                              cf::FormationShard(layout, hosted.first, hosted.count)};
}

// The partition of the world_state the process reads: its shard's, or the default one.
std::vector<std::string> WorldStatePartitions(const std::optional<wire::WorldShardView>& shard) {
  if (!shard) return {};
  return {wire::WorldShardPartition(shard->first_robot)};
}

// The process's shared endpoints: what its robots only read, and the writer of their commands.
struct HostEndpoints {
  HostEndpoints(const wire::Participant& participant, bool learned, HostedRobots hosted,
                const std::optional<wire::WorldShardView>& shard)
      : world_state_topic(wire::WorldStateTopic(participant)),
        run_control_topic(wire::RunControlTopic(participant)),
        command_topic(wire::CommandTopic(participant)),
        publisher(participant, {}),
        subscriber(participant, {}),
        world_state_subscriber(participant, WorldStatePartitions(shard)),
        command_publisher(participant, HostedPartitions(hosted)),
        command(command_publisher, command_topic, wire::CommandQos()),
        world_state(world_state_subscriber, world_state_topic, wire::WorldStateQos()),
        run_control(subscriber, run_control_topic, wire::RunControlReaderQos()),
        control_waitset(participant),
        wake(participant),
        tick_waitset(participant),
        model_waitset(participant) {
    if (learned) {
      policy = std::make_unique<PolicyEndpoints>(participant, subscriber);
      control_waitset.AttachReader(policy->reader.get());
      model_waitset.AttachReader(policy->reader.get());
    }
    control_waitset.AttachReader(world_state.get());
    control_waitset.AttachReader(run_control.get());
    tick_waitset.AttachGuard(wake);
    tick_waitset.AttachReader(run_control.get());
  }
  wire::Topic<swarm_wire_WorldState> world_state_topic;
  wire::Topic<swarm_wire_RunControl> run_control_topic;
  wire::Topic<swarm_wire_CommandBatch> command_topic;
  wire::Publisher publisher;    // default partition: the robots' experience writers
  wire::Subscriber subscriber;  // default partition: run_control, policy
  wire::Subscriber world_state_subscriber;  // the shard's partition, or the default one
  wire::Publisher command_publisher;        // every hosted robot's partition
  wire::Writer<swarm_wire_CommandBatch> command;  // one batch a tick: every hosted robot's
  wire::Reader<swarm_wire_WorldState> world_state;
  wire::Reader<swarm_wire_RunControl> run_control;
  std::unique_ptr<PolicyEndpoints> policy;
  wire::WaitSet control_waitset;  // readiness: world_state, run_control, policy
  wire::GuardCondition wake;      // raised by a listener that needs the loop
  wire::WaitSet tick_waitset;     // ticking: the wake guard, run_control
  wire::WaitSet model_waitset;    // the sync model wait: policy
};

class AgentHost {
 public:
  AgentHost(const core::config::RunConfig& config, const AgentHostOptions& options,
            const wire::Participant& participant)
      : config_(config),
        options_(options),
        hosted_{options.first_robot, options.robot_count},
        layout_(std::make_shared<const cf::ScenarioLayout>(cf::BuildLayout(config.scenario))),
        shape_(wire::MakeRunShape(config)),
        learned_(core::config::IsLearned(config.run.policy)),
        shard_(ShardOf(config, *layout_, hosted_)),
        ep_(participant, learned_, hosted_, shard_),
        control_(ep_.run_control, options.run_id, options.identities),
        world_filter_(shape_, options.run_id, options.identities, shard_),
        async_(config.learning.mode == core::config::LearningMode::kAsync) {
    std::set<std::uint32_t> models;
    for (int i = 0; i < options.robot_count; ++i) {
      const int id = options.first_robot + i;
      robots_.push_back(std::make_unique<RobotLink>(config, layout_, shape_, participant,
                                                    ep_.publisher, options.run_id,
                                                    options.identities, id, hosted_,
                                                    options.rejoin, options.frozen));
      if (const dds_entity_t reader = robots_.back()->NeighbourReader()) {
        tick_readers_.push_back(reader);
      }
      if (LearningLink* link = robots_.back()->Learning()) models.insert(link->Model());
    }
    if (!options.resume_from.empty() && !options.rejoin) {
      std::vector<LearningLink*> links;
      for (const auto& robot : robots_) {
        if (LearningLink* link = robot->Learning()) links.push_back(link);
      }
      ResumeLocalUpdates(options.resume_from, links);
    }
    if (ep_.policy) {
      models_.emplace(ep_.policy->reader, shape_, options.run_id, options.identities,
                      std::move(models));
    }
    const bool sync_model_wait = models_ && !options.frozen &&
                                 config.learning.mode == core::config::LearningMode::kSync;
    neighbour_timeout_ = std::chrono::milliseconds(config.runtime.neighbour_timeout_ms);
    // In sync mode a neighbour may still be waiting for the episode's model at tick 0; the world
    // waits the model timeout for that tick, and so does the neighbour exchange (a 200 ms wait
    // there let a model that reached two robots 200 ms apart drop a neighbour from Eq. 13).
    first_tick_timeout_ = sync_model_wait ? Seconds(config.learning.sync_timeout_s)
                                          : Clock::duration(neighbour_timeout_);
    if (!options.progress.empty()) {
      progress_.emplace(options.progress);
      if (!progress_->Error().empty()) {
        spdlog::warn("agents {}: {}; the hung-agent watch falls back to its slow rule", Name(),
                     progress_->Error());
      }
    }
    wire::DeclareIdentity(
        wire::IdentityFile(options.identities, wire::ProcessRole("command", hosted_.first)),
        ep_.command.get());
    writers_ = wire::WritersOf(participant);
    tick_readers_.push_back(ep_.world_state.get());
  }

  // The loop of agent_host_node.hpp, in phases: readiness; then the ticks; at the end drain and
  // report.
  int Run() {
    const wire::Readiness ready = AwaitReadiness();
    if (ready != wire::Readiness::kReady) return ready == wire::Readiness::kStopped ? 0 : 3;
    PlayTicks();
    Drain();
    if (models_) models_->Report();
    for (const auto& robot : robots_) robot->Report();
    spdlog::info("agents {}: {} world_state samples refused ({} malformed, {} from another "
                 "writer), {} run_control samples refused",
                 Name(), world_filter_.Dropped(), world_filter_.Malformed(),
                 world_filter_.Foreign(), control_.Refused());
    return 0;
  }

 private:
  // Every wait of the loop: the process's batched writes (RunAgentHost) leave first, so
  // whatever the loop wrote is on the wire while it waits for the answers (a no-op unbatched).
  void Block(const wire::WaitSet& waitset, Clock::duration d) {
    FlushWrites();
    waitset.Wait(d);
  }
  void FlushWrites() const {
    for (dds_entity_t writer : writers_) wire::FlushWriter(writer);
  }

  std::string Name() const {
    const int last = options_.first_robot + options_.robot_count - 1;
    return options_.robot_count == 1
               ? std::to_string(last)
               : std::to_string(options_.first_robot) + "-" + std::to_string(last);
  }

  // The process announces its robots (one tick -1 batch naming them all) once the world's
  // endpoints (its world_state writer, its command reader) and every robot's own are matched
  // (AgentHostOptions::rejoin: the world's only), through the readiness wait of
  // idl/readiness.hpp.
  struct ReadinessCheck {
    AgentHost& host;
    std::vector<bool> matched;
    std::size_t ready{0};

    wire::Readiness Check() {
      if (host.WorldMatched()) {
        for (std::size_t i = 0; i < host.robots_.size(); ++i) {
          if (matched[i] || !host.robots_[i]->EndpointsMatched(host.options_.rejoin, false)) {
            continue;
          }
          matched[i] = true;
          ++ready;
        }
      }
      if (ready == host.robots_.size()) {
        host.Announce();
        return wire::Readiness::kReady;
      }
      if (host.control_.StopReceived()) return wire::Readiness::kStopped;
      // Keep the (transient-local) models moving out of the reader: they would wake the
      // waitset at once, all through discovery.
      if (host.models_) host.models_->Take();
      return wire::Readiness::kWaiting;
    }
    void Block(Clock::duration d) { host.Block(host.ep_.control_waitset, d); }
    Clock::time_point Now() const { return Clock::now(); }
  };

  bool WorldMatched() const {
    return ep_.world_state.Matched() >= 1 && ep_.command.Matched() >= 1;
  }

  wire::Readiness AwaitReadiness() {
    ReadinessCheck check{*this, std::vector<bool>(robots_.size(), false)};
    const wire::Readiness r = wire::AwaitReadiness(
        check, Clock::now() + Seconds(config_.runtime.discovery_timeout_s));
    if (r == wire::Readiness::kTimedOut) {
      spdlog::error("agents {}: discovery timeout after {} s: world_state writers {}, command "
                    "readers {}",
                    Name(), config_.runtime.discovery_timeout_s, ep_.world_state.Matched(),
                    ep_.command.Matched());
      for (std::size_t i = 0; i < robots_.size(); ++i) {
        if (!check.matched[i]) robots_[i]->EndpointsMatched(options_.rejoin, true);
      }
    }
    return r;
  }

  // The readiness announcement: a tick -1 batch naming every robot of the process (the world's
  // barrier counts them).
  void Announce() {
    batch_.Begin(hosted_.first, options_.run_id, -1, -1);
    for (const auto& robot : robots_) {
      core::formation::Command ready;
      ready.robot_id = robot->RobotId();
      ready.tick = -1;
      batch_.Add(ready);
    }
    ep_.command.Write(batch_.msg());
    for (const auto& robot : robots_) spdlog::info("agent {}: ready", robot->RobotId());
  }

  // The tick's commands, once every robot has commanded: one batch in robot order, carrying the
  // process's refused samples since its last batch; a resent copy carries none, so nothing
  // counts twice.
  void WriteCommands() {
    batch_.Begin(hosted_.first, options_.run_id, current_.episode, current_.tick);
    for (const auto& robot : robots_) batch_.Add(robot->LastCommand());
    batch_.SetDrops(tick_dropped_);
    ep_.command.Write(batch_.msg());
    batch_.SetDrops({});
    commands_written_ = true;
  }

  // The newest tick's answers again (the resend rule of world_node.hpp): the robots' states,
  // and the commands once written.
  void ResendAnswers() {
    for (const auto& robot : robots_) robot->Resend();
    if (commands_written_) ep_.command.Write(batch_.msg());
  }

  // Where a tick runs (agent_host_node.hpp, "Where a tick runs"). The ticking state below is
  // guarded by mutex_; Advance() moves it as far as the samples that arrived allow, without
  // waiting, on whichever thread holds the mutex: a reader's listener (Cyclone's receive
  // thread) or this loop, which keeps the clock (deadlines, resends), waits for models and takes
  // what a listener left. A listener that finds the mutex taken, or leaves work that needs
  // the loop, raises the wake guard.
  enum class Phase {
    kBetweenTicks,    // waiting for the next world_state
    kGathering,       // tick current_: waiting for in-neighbour states
    kAwaitingModels,  // tick current_ waits for its episode's models (the loop's wait)
    kDone,            // run end, STOP, or a listener's failure
  };

  void PlayTicks() {
    barrier_.Begin(Clock::now());
    // No write of this process reaches these readers (a robot reads other processes' robots
    // only), so a listener never runs on a thread that holds mutex_.
    std::vector<std::unique_ptr<wire::DataListener>> listeners;
    for (dds_entity_t reader : tick_readers_) {
      listeners.push_back(std::make_unique<wire::DataListener>(reader, &AgentHost::OnData, this));
    }
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      ep_.wake.Reset();
      // run_control wakes tick_waitset until taken. STOP ends the ticking in every phase, also
      // mid-tick: a neighbour that took STOP first never answers this tick, and at an episode's
      // tick 0 the wait for it (and for the model) is learning.sync_timeout_s.
      if (control_.StopReceived()) phase_ = Phase::kDone;
      Advance();
      if (phase_ == Phase::kDone) break;
      if (phase_ == Phase::kAwaitingModels) {
        if (AwaitModels(current_.episode)) StartTick();
        continue;
      }
      const std::optional<Clock::time_point> wake = KeepClock(Clock::now());
      if (!wake) continue;  // the tick's deadline passed: what arrived since is taken next
      FlushWrites();
      loop_wakes_at_ = *wake;
      lock.unlock();
      ep_.tick_waitset.Wait(std::max(Clock::duration::zero(), *wake - Clock::now()));
      lock.lock();
    }
    lock.unlock();
    listeners.clear();  // waits for a listener call in progress
    if (failure_) std::rethrow_exception(failure_);
  }

  // A listener's call (Cyclone's receive thread): advances the tick if the loop is not at it.
  static void OnData(dds_entity_t /*reader*/, void* host) noexcept {
    static_cast<AgentHost*>(host)->OnSamples();
  }
  void OnSamples() noexcept {
    const std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    try {
      if (lock.owns_lock()) {
        Advance();
        FlushWrites();
        if (phase_ != Phase::kBetweenTicks && phase_ != Phase::kGathering) ep_.wake.Set();
        if (NextTimer() < loop_wakes_at_) ep_.wake.Set();
      } else {
        ep_.wake.Set();
      }
    } catch (...) {
      // A robot's logic threw: the loop ends the process with it (agent_host_node.hpp).
      if (lock.owns_lock()) {
        failure_ = std::current_exception();
        phase_ = Phase::kDone;
      }
      try {
        ep_.wake.Set();
      } catch (...) {  // the guard is gone: the loop still looks again at its next timer
      }
    }
  }

  // Under mutex_: the ticking state as far as the arrived samples allow (no wait).
  void Advance() {
    for (;;) {
      if (phase_ == Phase::kBetweenTicks) {
        if (!TakeNextTick()) return;
      } else if (phase_ == Phase::kGathering) {
        if (!CollectNeighbours()) return;
        FinishTick();
      } else {
        return;
      }
    }
  }

  // Between ticks: takes what arrived; closes the episodes it ends; starts the newest tick (or
  // hands it to the loop's model wait). Returns false when nothing more can be done now.
  bool TakeNextTick() {
    const bool stop = control_.StopReceived();
    std::vector<cf::WorldSnapshot> snapshots;
    bool run_end = false;
    TakeWorldStates(&snapshots, &run_end);
    // Models are taken as they come (they are installed per tick in async mode).
    if (models_) models_->Take();
    if (stop) {
      phase_ = Phase::kDone;
      return false;
    }
    if (snapshots.empty() && !run_end) return false;
    // An episode's final snapshot closes its last transition, even when the next episode's
    // first snapshot arrived with it.
    for (const cf::WorldSnapshot& s : snapshots) {
      if (s.end == cf::EpisodeEnd::kNone) continue;
      for (const auto& robot : robots_) robot->EndEpisode(s);
    }
    if (run_end) {
      phase_ = Phase::kDone;
      return false;
    }
    // Sync mode installs models only at an episode's first tick.
    if (models_ && async_) InstallModels();
    cf::WorldSnapshot& snapshot = snapshots.back();
    // Only the newest world_state needs a command; older ones (after a stall) are skipped. A
    // sample that starts no tick starts the wait for the next one anew.
    const bool again = snapshot.episode == last_episode_ && snapshot.tick == last_tick_;
    if (snapshot.end != cf::EpisodeEnd::kNone || again) {
      // The world wrote this tick again: some answer of it did not arrive.
      if (again) ResendAnswers();
      barrier_.Begin(Clock::now());
      return true;
    }
    const bool new_episode = snapshot.episode != last_episode_;
    current_ = std::move(snapshot);
    if (models_ && new_episode) {
      phase_ = Phase::kAwaitingModels;
      return false;
    }
    StartTick();
    return true;
  }

  // Tick k: every robot's agent_state(k) first (written for other processes, offered to this
  // one's), then each robot's command(k) as soon as its in-neighbours' states are in
  // (CollectNeighbours), or at the tick's deadline (KeepClock).
  void StartTick() {
    NoteTick(current_);
    for (const auto& robot : robots_) robot->Answer(current_);
    OfferLocalStates(current_.episode);
    const auto now = Clock::now();
    tick_deadline_ = now + (current_.tick == 0 ? first_tick_timeout_ : neighbour_timeout_);
    tick_dropped_ = TakeDropped();
    uncommanded_ = robots_.size();
    commands_written_ = false;
    barrier_.Begin(now);
    phase_ = Phase::kGathering;
  }

  // Takes the in-neighbour states that arrived; a robot whose states are all in commands. Every
  // reader is taken (done robots' too, so late duplicates are not left behind); a robot
  // commands once. True once every robot has commanded.
  bool CollectNeighbours() {
    for (const auto& robot : robots_) {
      if (robot->Gather() && !robot->Commanded()) CommandNow(*robot);
    }
    return uncommanded_ == 0;
  }

  void CommandNow(RobotLink& robot) {
    robot.Command(current_);
    if (--uncommanded_ == 0) WriteCommands();
  }

  void FinishTick() {
    if (progress_) progress_->Answered({current_.episode, current_.tick});
    barrier_.Begin(Clock::now());
    phase_ = Phase::kBetweenTicks;
  }

  // The loop's clock, both waits of idl/tick_barrier.hpp: while gathering, at the tick's
  // deadline the robots still waiting command without what did not come (left out of Eq. 13;
  // the command counts it) and nullopt is returned; before it, and between ticks, the tick's
  // own samples go out again every resend interval. Returns when to look again.
  std::optional<Clock::time_point> KeepClock(Clock::time_point now) {
    if (phase_ == Phase::kGathering) {
      if (now >= tick_deadline_) {
        for (const auto& robot : robots_) {
          if (!robot->Commanded()) CommandNow(*robot);
        }
        FinishTick();
        return std::nullopt;
      }
      GatheringResend resend{*this};
      return std::min(tick_deadline_, barrier_.ResendIfDue(resend, now));
    }
    BetweenTicksResend resend{*this};
    return barrier_.ResendIfDue(resend, now);
  }

  // When the loop must look next for the current phase (a listener that starts a wait earlier
  // than the loop's planned wake raises the wake guard).
  Clock::time_point NextTimer() const {
    return phase_ == Phase::kGathering ? tick_deadline_ : Clock::time_point::max();
  }

  // A neighbour may be waiting for these states as long as the answers are missing (the
  // commands are not written yet: they leave together once every robot has commanded).
  struct GatheringResend {
    AgentHost& host;
    void Resend() {
      for (const auto& robot : host.robots_) robot->Resend();
    }
  };
  // No tick came for a resend interval: the answers may have been lost (none before the first
  // tick).
  struct BetweenTicksResend {
    AgentHost& host;
    void Resend() {
      if (host.commands_written_) host.ResendAnswers();
    }
  };

  // The accepted world_state snapshots in arrival order, and whether the run ended.
  void TakeWorldStates(std::vector<cf::WorldSnapshot>* snapshots, bool* run_end) {
    ep_.world_state.TakeAllWithInfo([&](const swarm_wire_WorldState& m,
                                        const dds_sample_info_t& info) {
      std::optional<cf::WorldSnapshot> s = world_filter_.Accept(ep_.world_state.get(), m, info);
      if (!s) return;
      // A restarted world (another writer) replays its first episode from tick 0: answer it
      // even if these robots answered that very tick to the world that died.
      if (world_filter_.TakeWorldChanged()) {
        spdlog::warn("agents {}: a new world writer took over (world restarted)", Name());
        last_episode_ = -1;
        last_tick_ = -1;
      }
      if (m.phase == swarm_wire_kPhaseRunEnd) *run_end = true;
      snapshots->push_back(std::move(*s));
    });
  }

  // Within an episode, a tick is one world_state to the next (an episode's first may wait for a
  // model or for the learner): the typical tick of the resend clock.
  void NoteTick(const cf::WorldSnapshot& snapshot) {
    const auto now = Clock::now();
    if (snapshot.episode == last_episode_ && snapshot.tick == last_tick_ + 1) {
      barrier_.Observe(now - last_tick_at_);
    }
    last_tick_at_ = now;
    last_episode_ = snapshot.episode;
    last_tick_ = snapshot.tick;
  }

  void InstallModels() {
    for (const auto& robot : robots_) {
      if (LearningLink* link = robot->Learning()) link->InstallFrom(*models_);
    }
  }

  bool AllHoldModelsFor(int episode) {
    return std::all_of(robots_.begin(), robots_.end(), [episode](const auto& robot) {
      const LearningLink* link = robot->Learning();
      return link == nullptr || link->Holds(link->RequiredFor(episode));
    });
  }

  // Sync mode / first model: holds the tick until every robot holds the model for `episode`
  // (at most learning.sync_timeout_s, or until STOP: the learner that stops publishes nothing
  // more; the readiness wait of idl/readiness.hpp, the experience outboxes flushed at every
  // check).
  struct ModelCheck {
    AgentHost& host;
    int episode;

    wire::Readiness Check() {
      host.models_->Take();
      host.InstallModels();
      if (host.AllHoldModelsFor(episode)) return wire::Readiness::kReady;
      if (host.control_.StopReceived()) return wire::Readiness::kStopped;
      host.FlushExperience();
      return wire::Readiness::kWaiting;
    }
    void Block(Clock::duration d) { host.Block(host.ep_.model_waitset, d); }
    Clock::time_point Now() const { return Clock::now(); }
  };

  // False when STOP ended the wait (the tick is not answered).
  bool AwaitModels(int episode) {
    ModelCheck check{*this, episode};
    const wire::Readiness r =
        wire::AwaitReadiness(check, Clock::now() + Seconds(config_.learning.sync_timeout_s));
    if (r == wire::Readiness::kStopped) return false;
    for (const auto& robot : robots_) {
      LearningLink* link = robot->Learning();
      if (link != nullptr && !link->Holds(link->RequiredFor(episode))) {
        link->SyncTimedOut(episode, link->RequiredFor(episode));
      }
    }
    return true;
  }

  // The samples refused since the last report, by reason, which the next command carries (the
  // world sums them into metrics.json).
  runfiles::DropCounts TakeDropped() {
    runfiles::DropCounts now = world_filter_.Drops();
    now[runfiles::DropReason::kForeign] += control_.Refused();
    if (models_) now += models_->Drops();
    for (const auto& robot : robots_) now += robot->Drops();
    const runfiles::DropCounts delta = now.Since(dropped_reported_);
    dropped_reported_ = now;
    return delta;
  }

  // Each robot's agent_state(k) to its in-neighbours of this process (robot_link_node.hpp,
  // "Neighbour exchange").
  void OfferLocalStates(int episode) {
    for (const auto& robot : robots_) {
      for (int j : robot->Agent().InNeighbours()) {
        if (!hosted_.Holds(j)) continue;
        robot->Offer(episode, robots_[static_cast<std::size_t>(j - hosted_.first)]->State());
      }
    }
  }

  void FlushExperience() {
    for (const auto& robot : robots_) {
      if (LearningLink* link = robot->Learning()) link->Flush();
    }
  }

  // At exit: a bounded wait for the outboxes to drain (the learner wants the last episode).
  void Drain() {
    const auto deadline = Clock::now() + std::chrono::seconds(2);
    const auto drained = [this] {
      return std::all_of(robots_.begin(), robots_.end(), [](const auto& robot) {
        return robot->Learning() == nullptr || robot->Learning()->Drained();
      });
    };
    for (;;) {
      FlushExperience();
      FlushWrites();
      if (drained() || Clock::now() >= deadline) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const auto acks_deadline = Clock::now() + std::chrono::seconds(2);
    for (const auto& robot : robots_) {
      if (LearningLink* link = robot->Learning()) {
        link->WaitForAcks(std::max(Clock::duration::zero(), acks_deadline - Clock::now()));
      }
    }
  }

  const core::config::RunConfig& config_;
  const AgentHostOptions& options_;
  const HostedRobots hosted_;  ///< this process's robots
  /// The scenario's layout, one for the process's robots (RobotAgent).
  const std::shared_ptr<const cf::ScenarioLayout> layout_;
  const wire::RunShape shape_;  ///< what every sample must fit (idl/run_shape.hpp)
  const bool learned_;
  const std::optional<wire::WorldShardView> shard_;  ///< the world_state it reads (nullopt: all)
  HostEndpoints ep_;
  wire::RunControlWatch control_;
  wire::WorldStateFilter world_filter_;
  std::vector<std::unique_ptr<RobotLink>> robots_;
  std::optional<ModelInbox> models_;
  std::chrono::milliseconds neighbour_timeout_{0};
  Clock::duration first_tick_timeout_{0};
  runfiles::DropCounts dropped_reported_;
  const bool async_;
  std::vector<dds_entity_t> writers_;  ///< every writer of the process (FlushWrites)
  std::vector<dds_entity_t> tick_readers_;  ///< world_state and agent_state: listened to
  // The ticking state (PlayTicks), guarded by mutex_.
  std::mutex mutex_;
  Phase phase_{Phase::kBetweenTicks};
  wire::TickBarrier barrier_;
  cf::WorldSnapshot current_;  ///< the tick being answered
  Clock::time_point tick_deadline_;
  runfiles::DropCounts tick_dropped_;  ///< reported by the tick's batch
  wire::CommandBatchMessage batch_;    ///< the newest batch written (announcement or tick)
  bool commands_written_{false};       ///< the current tick's batch is written
  std::size_t uncommanded_{0};
  Clock::time_point loop_wakes_at_{Clock::time_point::max()};
  std::exception_ptr failure_;
  // The newest tick answered (episode, tick) and when its world_state came.
  int last_episode_{-1};
  int last_tick_{-1};
  Clock::time_point last_tick_at_;
  // For the orchestrator's hung-agent watch: the newest tick answered.
  std::optional<runfiles::ProgressBeacon> progress_;
};

}  // namespace

int RunAgentHost(const core::config::RunConfig& config, const AgentHostOptions& options) {
  const int robots = core::config::RobotCount(config.scenario);
  if (options.robot_count < 1 || options.first_robot < 0 ||
      options.first_robot + options.robot_count > robots) {
    throw std::invalid_argument(
        "robots " + std::to_string(options.first_robot) + " .. " +
        std::to_string(options.first_robot + options.robot_count - 1) +
        " are not all in the scenario (robots 0 .. " + std::to_string(robots - 1) + ")");
  }
  // Batched writes when the process hosts several robots: a tick's commands (one writer, an
  // instance per robot) leave as one message. A process of one robot writes one command a tick:
  // nothing to batch, so it keeps the run's configuration as it is.
  const char* uri = std::getenv("CYCLONEDDS_URI");
  const std::string run_uri = uri != nullptr ? uri : "";
  const wire::Participant participant(
      options.domain_id, options.robot_count > 1 ? wire::WithBatchedWrites(run_uri) : "");
  spdlog::info("agents {} .. {}: domain {}", options.first_robot,
               options.first_robot + options.robot_count - 1, options.domain_id);
  AgentHost host(config, options, participant);
  return host.Run();
}

}  // namespace swarm::robot_agent
