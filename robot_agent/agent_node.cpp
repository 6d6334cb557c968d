#include "robot_agent/agent_node.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/formation/layout.hpp"
#include "core/formation/learning_setup.hpp"
#include "idl/entities.hpp"
#include "idl/formation_convert.hpp"
#include "idl/learning_convert.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/world_state_filter.hpp"
#include "robot_agent/experience_outbox.hpp"
#include "robot_agent/robot_agent.hpp"

namespace swarm::robot_agent {

namespace {

using Clock = std::chrono::steady_clock;
namespace cf = core::formation;

std::vector<std::string> Partitions(const std::vector<int>& robot_ids) {
  std::vector<std::string> out;
  for (int id : robot_ids) out.push_back(wire::RobotPartition(id));
  return out;
}

// Robots that read this robot's agent_state (those that list it as an in-neighbour).
std::vector<int> OutNeighbours(const cf::ScenarioLayout& layout, int robot_id) {
  std::vector<int> out;
  for (const cf::RobotLayout& r : layout.robots) {
    for (const cf::InNeighbour& n : r.in_neighbours) {
      if (n.robot_id == robot_id) out.push_back(r.id);
    }
  }
  return out;
}

// The learner traffic of a learned policy: the model reader and (unless frozen) the experience
// writer.
struct LearningEndpoints {
  LearningEndpoints(const wire::Participant& participant, const wire::Publisher& publisher,
                    const wire::Subscriber& subscriber, bool frozen)
      : policy_topic(wire::PolicyTopic(participant)),
        experience_topic(wire::ExperienceTopic(participant)),
        policy(subscriber, policy_topic, wire::PolicyQos()) {
    if (!frozen) {
      experience = std::make_unique<wire::Writer<swarm_wire_Experience>>(
          publisher, experience_topic, wire::ExperienceQos());
    }
  }
  wire::Topic<swarm_wire_Policy> policy_topic;
  wire::Topic<swarm_wire_Experience> experience_topic;
  wire::Reader<swarm_wire_Policy> policy;
  std::unique_ptr<wire::Writer<swarm_wire_Experience>> experience;
};

struct AgentEndpoints {
  AgentEndpoints(const wire::Participant& participant, int robot_id,
                 const std::vector<int>& in_neighbours, bool has_out_neighbours, bool learned,
                 bool frozen)
      : world_state_topic(wire::WorldStateTopic(participant)),
        agent_state_topic(wire::AgentStateTopic(participant)),
        command_topic(wire::CommandTopic(participant)),
        run_control_topic(wire::RunControlTopic(participant)),
        publisher(participant, {}),
        subscriber(participant, {}),
        own_publisher(participant, Partitions({robot_id})),
        world_state(subscriber, world_state_topic, wire::WorldStateQos()),
        run_control(subscriber, run_control_topic, wire::RunControlQos()),
        command(own_publisher, command_topic, wire::CommandQos()),
        control_waitset(participant),
        neighbour_waitset(participant) {
    if (has_out_neighbours) {
      agent_state_out = std::make_unique<wire::Writer<swarm_wire_AgentState>>(
          own_publisher, agent_state_topic, wire::AgentStateQos());
    }
    if (!in_neighbours.empty()) {
      neighbour_subscriber =
          std::make_unique<wire::Subscriber>(participant, Partitions(in_neighbours));
      agent_state_in = std::make_unique<wire::Reader<swarm_wire_AgentState>>(
          *neighbour_subscriber, agent_state_topic, wire::AgentStateQos());
      neighbour_waitset.AttachReader(agent_state_in->get());
    }
    if (learned) {
      learning = std::make_unique<LearningEndpoints>(participant, publisher, subscriber, frozen);
      control_waitset.AttachReader(learning->policy.get());
    }
    control_waitset.AttachReader(world_state.get());
    control_waitset.AttachReader(run_control.get());
  }
  // The robot's own topic entities (Cyclone shares the topic among the entities of one
  // participant that name it).
  wire::Topic<swarm_wire_WorldState> world_state_topic;
  wire::Topic<swarm_wire_AgentState> agent_state_topic;
  wire::Topic<swarm_wire_Command> command_topic;
  wire::Topic<swarm_wire_RunControl> run_control_topic;
  wire::Publisher publisher;    // default partition: experience
  wire::Subscriber subscriber;  // default partition: world_state, run_control, policy
  wire::Publisher own_publisher;  // this robot's partition: command, agent_state
  wire::Reader<swarm_wire_WorldState> world_state;
  wire::Reader<swarm_wire_RunControl> run_control;
  wire::Writer<swarm_wire_Command> command;
  std::unique_ptr<wire::Writer<swarm_wire_AgentState>> agent_state_out;
  std::unique_ptr<wire::Subscriber> neighbour_subscriber;
  std::unique_ptr<wire::Reader<swarm_wire_AgentState>> agent_state_in;
  std::unique_ptr<LearningEndpoints> learning;
  wire::WaitSet control_waitset;
  wire::WaitSet neighbour_waitset;
};

// Waits until this agent's own endpoints are matched; see AgentNodeOptions::rejoin.
bool AwaitReadiness(const AgentEndpoints& ep, wire::RunControlWatch& control,
                    std::size_t in_degree, std::size_t out_degree,
                    const AgentNodeOptions& options, double timeout_s, bool* stop) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s));
  for (;;) {
    const bool world = ep.world_state.Matched() >= 1 && ep.command.Matched() >= 1;
    const bool neighbours =
        options.rejoin || ((!ep.agent_state_in || ep.agent_state_in->Matched() >= in_degree) &&
                           (!ep.agent_state_out || ep.agent_state_out->Matched() >= out_degree));
    if (world && neighbours) return true;
    if (control.StopReceived()) {
      *stop = true;
      return false;
    }
    if (Clock::now() >= deadline) {
      spdlog::error(
          "agent {}: discovery timeout after {} s: world_state writers {}, command readers {}, "
          "neighbour writers {}/{}, neighbour readers {}/{}",
          options.robot_id, timeout_s, ep.world_state.Matched(), ep.command.Matched(),
          ep.agent_state_in ? ep.agent_state_in->Matched() : 0, in_degree,
          ep.agent_state_out ? ep.agent_state_out->Matched() : 0, out_degree);
      return false;
    }
    ep.control_waitset.Wait(std::chrono::milliseconds(10));
  }
}

// In-neighbours' agent_state(episode, tick), gathered until all arrived or the timeout passed.
// Every wire::kResendAfter of waiting calls resend() (this agent's own state goes out again: a
// neighbour may be waiting for it just as long).
template <typename Resend>
std::vector<cf::AgentState> GatherNeighbours(const AgentEndpoints& ep,
                                             const std::vector<int>& in_neighbours,
                                             std::uint64_t run_id, int episode, int tick,
                                             std::chrono::milliseconds timeout, Resend&& resend) {
  std::vector<cf::AgentState> states;
  if (!ep.agent_state_in) return states;
  std::vector<bool> have(in_neighbours.size(), false);
  const auto deadline = Clock::now() + timeout;
  auto resend_at = Clock::now() + wire::kResendAfter;
  for (;;) {
    ep.agent_state_in->TakeAll([&](const swarm_wire_AgentState& m) {
      // States of earlier ticks are late leftovers of a timed-out tick: drop them.
      if (m.run_id != run_id || m.episode != episode || m.tick != tick) return;
      for (std::size_t i = 0; i < in_neighbours.size(); ++i) {
        if (static_cast<std::uint32_t>(in_neighbours[i]) == m.robot_id && !have[i]) {
          have[i] = true;
          states.push_back(wire::FromWire(m));
        }
      }
    });
    if (states.size() == in_neighbours.size()) return states;
    const auto now = Clock::now();
    if (now >= deadline) return states;
    if (now >= resend_at) {
      resend();
      resend_at = now + wire::kResendAfter;
    }
    ep.neighbour_waitset.Wait(std::min(deadline, resend_at) - now);
  }
}

// The learned policy's side of the loop: models in, experience out.
class LearningLink {
 public:
  LearningLink(const core::config::RunConfig& config, const AgentNodeOptions& options,
               LearnedPolicy* policy, const LearningEndpoints* ep)
      : config_(config),
        options_(options),
        model_(static_cast<std::uint32_t>(cf::ModelOf(config.learning, options.robot_id))),
        policy_(policy),
        ep_(ep),
        outbox_(options.robot_id, config.learning.experience_batch,
                options.rejoin ? static_cast<std::uint32_t>(getpid()) : 0) {}

  // Installs the newest model of this robot among the samples that arrived.
  void TakeModels() {
    std::optional<core::learning::QPolicySnapshot> newest;
    ep_->policy.TakeAllWithInfo([&](const swarm_wire_Policy& m, const dds_sample_info_t& info) {
      if (m.run_id != options_.run_id || m.model_id != model_) return;
      try {
        core::learning::QPolicySnapshot s = wire::FromWire(m);
        // Publication to arrival here, on one host's clock (the learner's write timestamp).
        latency_ms_sum_ += static_cast<double>(dds_time() - info.source_timestamp) * 1e-6;
        ++received_;
        if (!newest || s.version >= newest->version) newest = std::move(s);
      } catch (const std::invalid_argument& e) {
        ++dropped_;
        spdlog::warn("agent {}: dropped a malformed model: {}", options_.robot_id, e.what());
      }
    });
    if (!newest || (policy_->HasModel() && newest->version < policy_->Version())) return;
    policy_->Install(*newest);
    ++installs_;
  }

  // Sync mode / first model: holds the tick until the model for `episode` is here.
  void AwaitModelFor(int episode, const AgentEndpoints& ep) {
    const bool sync = config_.learning.mode == core::config::LearningMode::kSync;
    const std::uint32_t required =
        sync && !options_.frozen ? cf::RequiredVersion(config_.learning, episode) : 0;
    TakeModels();
    if (policy_->HasModel() && policy_->Version() >= required) return;
    if (!sync && policy_->HasModel()) return;
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(config_.learning.sync_timeout_s));
    while (Clock::now() < deadline) {
      Flush();
      ep.control_waitset.Wait(std::chrono::milliseconds(5));
      TakeModels();
      if (policy_->HasModel() && policy_->Version() >= required) return;
    }
    ++sync_timeouts_;
    spdlog::warn("agent {}: no model version {} for episode {} after {} s; acting with {}",
                 options_.robot_id, required, episode, config_.learning.sync_timeout_s,
                 policy_->HasModel() ? std::to_string(policy_->Version()) : "none");
  }

  // Moves the policy's new transitions to the outbox; closes the episode on its final snapshot.
  void Collect(int episode, bool episode_over) {
    if (options_.frozen) return;
    outbox_.Add(episode, policy_->Version(), policy_->TakeExperience());
    if (episode_over) outbox_.CloseEpisode(episode, policy_->Version());
    Flush();
  }

  // Sends what the writer takes without blocking.
  void Flush() {
    if (!ep_->experience) return;
    while (!outbox_.Empty()) {
      message_.Fill(outbox_.Front(), options_.run_id);
      if (!ep_->experience->TryWrite(message_.msg())) {
        ++deferred_writes_;
        return;
      }
      outbox_.Pop();
    }
  }

  // At exit: a bounded wait for the outbox to drain (the learner wants the last episode).
  void Drain() {
    const auto deadline = Clock::now() + std::chrono::seconds(2);
    while (!outbox_.Empty() && Clock::now() < deadline) {
      Flush();
      if (!outbox_.Empty()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (ep_->experience) ep_->experience->WaitForAcks(std::chrono::seconds(2));
  }

  void Report() const {
    spdlog::info("agent {}: {} model installs (version {}), {} sync timeouts, {} deferred "
                 "experience writes, {} malformed models dropped, {} batches unsent",
                 options_.robot_id, installs_, policy_->Version(), sync_timeouts_,
                 deferred_writes_, dropped_, outbox_.Ready());
    if (received_ > 0) {
      spdlog::info("agent {}: model broadcast latency {:.2f} ms mean over {} samples",
                   options_.robot_id, latency_ms_sum_ / static_cast<double>(received_),
                   received_);
    }
  }

 private:
  const core::config::RunConfig& config_;
  const AgentNodeOptions& options_;
  std::uint32_t model_;
  LearnedPolicy* policy_;
  const LearningEndpoints* ep_;
  ExperienceOutbox outbox_;
  wire::ExperienceMessage message_;
  std::uint64_t installs_{0};
  std::uint64_t sync_timeouts_{0};
  std::uint64_t deferred_writes_{0};
  std::uint64_t dropped_{0};
  std::uint64_t received_{0};
  double latency_ms_sum_{0.0};
};

}  // namespace

struct AgentNode::State {
  State(const core::config::RunConfig& run_config, const wire::Participant& participant,
        const AgentNodeOptions& node_options)
      : config(run_config),
        options(node_options),
        layout(cf::BuildLayout(config.scenario)),
        agent(config.scenario, options.robot_id,
              MakePolicy(config.run.policy, config, options.frozen), config.run.seed),
        out_neighbours(OutNeighbours(layout, options.robot_id)),
        ep(participant, options.robot_id, agent.InNeighbours(), !out_neighbours.empty(),
           agent.Learned() != nullptr, options.frozen) {
    if (agent.Learned() != nullptr) {
      link.emplace(config, options, agent.Learned(), ep.learning.get());
    }
  }
  const core::config::RunConfig& config;
  const AgentNodeOptions options;
  const cf::ScenarioLayout layout;
  RobotAgent agent;
  const std::vector<int> out_neighbours;
  AgentEndpoints ep;
  std::optional<LearningLink> link;
};

AgentNode::AgentNode(const core::config::RunConfig& config, const wire::Participant& participant,
                     const AgentNodeOptions& options)
    : state_(std::make_unique<State>(config, participant, options)) {
  const State& s = *state_;
  spdlog::info("agent {}: domain {}, in-neighbours {}, out-neighbours {}{}{}", options.robot_id,
               options.domain_id, s.agent.InNeighbours().size(), s.out_neighbours.size(),
               options.rejoin ? ", rejoining" : "", s.link ? ", learned policy" : "");
  wire::DeclareIdentity(
      wire::IdentityFile(options.identities, "command_" + std::to_string(options.robot_id)),
      s.ep.command.get());
}

AgentNode::~AgentNode() = default;

int AgentNode::Run() {
  State& s = *state_;
  const core::config::RunConfig& config = s.config;
  const AgentNodeOptions& options = s.options;
  const cf::ScenarioLayout& layout = s.layout;
  RobotAgent& agent = s.agent;
  const AgentEndpoints& ep = s.ep;
  std::optional<LearningLink>& link = s.link;
  const std::vector<int>& in_neighbours = agent.InNeighbours();
  const std::vector<int>& out_neighbours = s.out_neighbours;

  bool stop = false;
  wire::RunControlWatch control(ep.run_control, options.run_id, options.identities);
  if (!AwaitReadiness(ep, control, in_neighbours.size(), out_neighbours.size(), options,
                      config.runtime.discovery_timeout_s, &stop)) {
    return stop ? 0 : 3;
  }
  // The readiness announcement: command with tick -1 (the world's barrier counts these).
  cf::Command ready;
  ready.robot_id = options.robot_id;
  ready.tick = -1;
  ep.command.Write(wire::ToWire(ready, options.run_id, -1));
  spdlog::info("agent {}: ready", options.robot_id);

  const auto neighbour_timeout = std::chrono::milliseconds(config.runtime.neighbour_timeout_ms);
  const bool async = config.learning.mode == core::config::LearningMode::kAsync;
  // In sync mode a neighbour may still be waiting for the episode's model at tick 0; the world
  // waits the model timeout for that tick, and so does the neighbour exchange (a 200 ms wait
  // there let a model that reached the robots 200 ms apart drop a neighbour from Eq. 13).
  const bool sync_model_wait = link && !async && !options.frozen;
  const auto first_tick_timeout =
      sync_model_wait ? std::chrono::duration_cast<std::chrono::milliseconds>(
                            std::chrono::duration<double>(config.learning.sync_timeout_s))
                      : neighbour_timeout;
  int last_episode = -1;
  int last_tick = -1;
  int ended_episode = -1;
  wire::WorldStateFilter world_filter(layout, options.run_id, options.identities);
  std::uint64_t dropped_reported = 0;
  std::uint64_t commands = 0;
  std::vector<cf::WorldSnapshot> snapshots;
  std::vector<int> awaited;
  // This agent's answer to the newest tick, written again while no newer tick comes (the resend
  // rule of world_node.hpp); the copy reports no refused samples, so nothing counts twice.
  std::optional<swarm_wire_AgentState> sent_state;
  std::optional<swarm_wire_Command> sent_command;
  std::uint64_t resends = 0;
  const auto resend = [&] {
    if (sent_state) ep.agent_state_out->Write(*sent_state);
    if (sent_command) ep.command.Write(*sent_command);
    ++resends;
  };
  for (;;) {
    const bool woke = ep.control_waitset.Wait(wire::kResendAfter);
    if (control.StopReceived()) break;
    if (!woke && sent_command) resend();
    snapshots.clear();
    bool run_end = false;
    ep.world_state.TakeAllWithInfo([&](const swarm_wire_WorldState& m,
                                       const dds_sample_info_t& info) {
      std::optional<cf::WorldSnapshot> s = world_filter.Accept(ep.world_state.get(), m, info);
      if (!s) return;
      // A restarted world (another writer) replays its first episode from tick 0: answer it
      // even if this agent answered that very tick to the world that died.
      if (world_filter.TakeWorldChanged()) {
        spdlog::warn("agent {}: a new world writer took over (world restarted)",
                     options.robot_id);
        last_episode = -1;
        last_tick = -1;
      }
      if (m.phase == swarm_wire_kPhaseRunEnd) run_end = true;
      snapshots.push_back(std::move(*s));
    });
    // An episode's final snapshot closes its last transition, even when the next episode's first
    // snapshot arrived with it.
    for (const cf::WorldSnapshot& s : snapshots) {
      if (s.end == cf::EpisodeEnd::kNone || s.episode == ended_episode) continue;
      ended_episode = s.episode;
      agent.EndEpisode(s);
      if (link) link->Collect(s.episode, /*episode_over=*/true);
    }
    if (run_end) break;
    if (link && async) link->TakeModels();
    // Only the newest world_state needs a command; older ones (after a stall) are skipped.
    if (snapshots.empty() || snapshots.back().end != cf::EpisodeEnd::kNone) continue;
    const cf::WorldSnapshot& snapshot = snapshots.back();
    if (snapshot.episode == last_episode && snapshot.tick == last_tick) {
      resend();  // the world wrote this tick again: some answer of it did not arrive
      continue;
    }
    if (link && snapshot.episode != last_episode) link->AwaitModelFor(snapshot.episode, ep);
    last_episode = snapshot.episode;
    last_tick = snapshot.tick;

    sent_command.reset();
    sent_state.reset();
    if (ep.agent_state_out) {
      sent_state = wire::ToWire(AgentStateFromSnapshot(snapshot, options.robot_id),
                                options.run_id, snapshot.episode);
      ep.agent_state_out->Write(*sent_state);
    }
    // A neighbour the world flags held is not answering: nobody waits for its state.
    awaited.clear();
    for (int j : in_neighbours) {
      const auto u = static_cast<std::size_t>(j);
      if (u >= snapshot.robots.size() || !snapshot.robots[u].held) awaited.push_back(j);
    }
    const std::vector<cf::AgentState> neighbours = GatherNeighbours(
        ep, awaited, options.run_id, snapshot.episode, snapshot.tick,
        snapshot.tick == 0 ? first_tick_timeout : neighbour_timeout, resend);
    cf::Command command = agent.Act(snapshot, neighbours);
    const std::uint64_t dropped = world_filter.Dropped() + control.Refused();
    command.dropped_samples = static_cast<std::uint32_t>(dropped - dropped_reported);
    dropped_reported = dropped;
    sent_command = wire::ToWire(command, options.run_id, snapshot.episode);
    ep.command.Write(*sent_command);
    sent_command->dropped_samples = 0;
    ++commands;
    if (link) link->Collect(snapshot.episode, /*episode_over=*/false);
  }
  if (link) {
    link->Drain();
    link->Report();
  }
  spdlog::info("agent {}: done, {} commands ({} resends), {} missing neighbour states, {} "
               "world_state samples refused ({} malformed, {} from another writer), {} "
               "run_control samples refused",
               options.robot_id, commands, resends, agent.MissingNeighbours(),
               world_filter.Dropped(), world_filter.Malformed(), world_filter.Foreign(),
               control.Refused());
  return 0;
}

}  // namespace swarm::robot_agent
