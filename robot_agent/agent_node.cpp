#include "robot_agent/agent_node.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "core/formation/layout.hpp"
#include "idl/entities.hpp"
#include "idl/formation_convert.hpp"
#include "idl/qos_profiles.hpp"
#include "robot_agent/robot_agent.hpp"

namespace swarm::robot_agent {

namespace {

using Clock = std::chrono::steady_clock;
namespace cf = core::formation;

std::vector<std::string> Partitions(const std::vector<int>& robot_ids) {
  std::vector<std::string> out;
  for (int id : robot_ids) out.push_back(AgentStatePartition(id));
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

struct AgentEndpoints {
  AgentEndpoints(int domain_id, int robot_id, const std::vector<int>& in_neighbours,
                 bool has_out_neighbours)
      : participant(domain_id),
        world_state_topic(wire::WorldStateTopic(participant)),
        agent_state_topic(wire::AgentStateTopic(participant)),
        command_topic(wire::CommandTopic(participant)),
        run_control_topic(wire::RunControlTopic(participant)),
        publisher(participant, {}),
        subscriber(participant, {}),
        world_state(subscriber, world_state_topic, wire::WorldStateQos()),
        run_control(subscriber, run_control_topic, wire::RunControlQos()),
        command(publisher, command_topic, wire::CommandQos()),
        control_waitset(participant),
        neighbour_waitset(participant) {
    if (has_out_neighbours) {
      own_publisher = std::make_unique<wire::Publisher>(participant, Partitions({robot_id}));
      agent_state_out = std::make_unique<wire::Writer<swarm_wire_AgentState>>(
          *own_publisher, agent_state_topic, wire::AgentStateQos());
    }
    if (!in_neighbours.empty()) {
      neighbour_subscriber =
          std::make_unique<wire::Subscriber>(participant, Partitions(in_neighbours));
      agent_state_in = std::make_unique<wire::Reader<swarm_wire_AgentState>>(
          *neighbour_subscriber, agent_state_topic, wire::AgentStateQos());
      neighbour_waitset.AttachReader(agent_state_in->get());
    }
    control_waitset.AttachReader(world_state.get());
    control_waitset.AttachReader(run_control.get());
  }
  wire::Participant participant;
  wire::Topic<swarm_wire_WorldState> world_state_topic;
  wire::Topic<swarm_wire_AgentState> agent_state_topic;
  wire::Topic<swarm_wire_Command> command_topic;
  wire::Topic<swarm_wire_RunControl> run_control_topic;
  wire::Publisher publisher;
  wire::Subscriber subscriber;
  wire::Reader<swarm_wire_WorldState> world_state;
  wire::Reader<swarm_wire_RunControl> run_control;
  wire::Writer<swarm_wire_Command> command;
  std::unique_ptr<wire::Publisher> own_publisher;
  std::unique_ptr<wire::Writer<swarm_wire_AgentState>> agent_state_out;
  std::unique_ptr<wire::Subscriber> neighbour_subscriber;
  std::unique_ptr<wire::Reader<swarm_wire_AgentState>> agent_state_in;
  wire::WaitSet control_waitset;
  wire::WaitSet neighbour_waitset;
};

bool StopRequested(const AgentEndpoints& ep, std::uint64_t run_id) {
  bool stop = false;
  ep.run_control.TakeAll([&](const swarm_wire_RunControl& m) {
    stop |= m.run_id == run_id && m.command == swarm_wire_kControlStop;
  });
  return stop;
}

// Waits until this agent's own endpoints are matched; see AgentNodeOptions::rejoin.
bool AwaitReadiness(const AgentEndpoints& ep, std::size_t in_degree, std::size_t out_degree,
                    const AgentNodeOptions& options, double timeout_s, bool* stop) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s));
  for (;;) {
    const bool world = ep.world_state.Matched() >= 1 && ep.command.Matched() >= 1;
    const bool neighbours =
        options.rejoin || ((!ep.agent_state_in || ep.agent_state_in->Matched() >= in_degree) &&
                           (!ep.agent_state_out || ep.agent_state_out->Matched() >= out_degree));
    if (world && neighbours) return true;
    if (StopRequested(ep, options.run_id)) {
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
std::vector<cf::AgentState> GatherNeighbours(const AgentEndpoints& ep,
                                             const std::vector<int>& in_neighbours,
                                             std::uint64_t run_id, int episode, int tick,
                                             std::chrono::milliseconds timeout) {
  std::vector<cf::AgentState> states;
  if (!ep.agent_state_in) return states;
  std::vector<bool> have(in_neighbours.size(), false);
  const auto deadline = Clock::now() + timeout;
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
    ep.neighbour_waitset.Wait(deadline - now);
  }
}

}  // namespace

std::string AgentStatePartition(int robot_id) { return "swarm.robot." + std::to_string(robot_id); }

int RunAgentNode(const core::config::RunConfig& config, const AgentNodeOptions& options) {
  const cf::ScenarioLayout layout = cf::BuildLayout(config.scenario);
  RobotAgent agent(config.scenario, options.robot_id,
                   MakePolicy(config.run.policy, config.scenario), config.run.seed);
  const std::vector<int>& in_neighbours = agent.InNeighbours();
  const std::vector<int> out_neighbours = OutNeighbours(layout, options.robot_id);
  AgentEndpoints ep(options.domain_id, options.robot_id, in_neighbours, !out_neighbours.empty());
  spdlog::info("agent {}: domain {}, in-neighbours {}, out-neighbours {}{}", options.robot_id,
               options.domain_id, in_neighbours.size(), out_neighbours.size(),
               options.rejoin ? ", rejoining" : "");

  bool stop = false;
  if (!AwaitReadiness(ep, in_neighbours.size(), out_neighbours.size(), options,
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
  int last_episode = -1;
  int last_tick = -1;
  std::uint64_t commands = 0;
  for (;;) {
    ep.control_waitset.Wait(std::chrono::seconds(1));
    if (StopRequested(ep, options.run_id)) break;
    // Only the newest world_state matters; older ones (after a stall) are skipped.
    std::optional<cf::WorldSnapshot> snapshot;
    bool run_end = false;
    ep.world_state.TakeAll([&](const swarm_wire_WorldState& m) {
      if (m.run_id != options.run_id) return;
      if (m.phase == swarm_wire_kPhaseRunEnd) run_end = true;
      snapshot = wire::FromWire(m);
    });
    if (run_end) break;
    if (!snapshot || snapshot->end != cf::EpisodeEnd::kNone) continue;
    if (snapshot->episode == last_episode && snapshot->tick == last_tick) continue;
    last_episode = snapshot->episode;
    last_tick = snapshot->tick;

    if (ep.agent_state_out) {
      ep.agent_state_out->Write(wire::ToWire(AgentStateFromSnapshot(*snapshot, options.robot_id),
                                             options.run_id, snapshot->episode));
    }
    const std::vector<cf::AgentState> neighbours = GatherNeighbours(
        ep, in_neighbours, options.run_id, snapshot->episode, snapshot->tick, neighbour_timeout);
    const cf::Command command = agent.Act(*snapshot, neighbours);
    ep.command.Write(wire::ToWire(command, options.run_id, snapshot->episode));
    ++commands;
  }
  spdlog::info("agent {}: done, {} commands, {} missing neighbour states", options.robot_id,
               commands, agent.MissingNeighbours());
  return 0;
}

}  // namespace swarm::robot_agent
