#pragma once
/// One robot agent over DDS (run by swarm-agent, robot_agent/agent_host_node.hpp): answers every
/// world_state(k) with its agent_state(k) to its graph out-neighbours, waits (bounded) for its
/// in-neighbours' agent_state(k), and publishes command(k) computed by RobotAgent (Eq. 13-14).
///
/// Endpoints (DDS.md: few per robot): readers swarm/world_state, swarm/run_control and
/// swarm/agent_state (only with in-neighbours); writers swarm/command and swarm/agent_state (only
/// with out-neighbours). A learned policy adds a swarm/policy reader (the models, transient-local)
/// and, unless frozen, a swarm/experience writer.
///
/// Learning (learner/learner.hpp): the agent acts with the newest model version it holds. In
/// sync mode it waits at the start of episode e until it holds version RequiredVersion(e) (at
/// most learning.sync_timeout_s; the world waits for tick-0 commands as long), so the run is
/// reproducible. In async mode it installs whatever arrives, at any tick. Transitions go out in
/// batches through an ExperienceOutbox; a write that would block is retried on later ticks.
///
/// Neighbour exchange: one DDS partition per robot (wire::RobotPartition). Each agent writes its
/// agent_state and its commands in its own partition and reads the agent_state partitions of its
/// in-neighbours N_i only. The restriction is applied at discovery time, so a writer sends only
/// to the readers of its out-neighbours and an agent is never woken by a non-neighbour. A
/// content filter would keep every agent_state flowing to every agent (Cyclone 0.10 filters in
/// the receiving reader), i.e. N^2 samples per tick, and a keyed-topic-per-robot design would
/// multiply the endpoints that discovery has to announce.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "core/config/run_config.hpp"
#include "idl/entities.hpp"

namespace swarm::robot_agent {

struct AgentNodeOptions {
  int domain_id{0};
  std::uint64_t run_id{0};
  /// The run's identity folder (idl/provenance.hpp): whose samples to accept.
  std::filesystem::path identities;
  int robot_id{0};
  /// A restarted agent joins a running world: it waits only for the world's endpoints, not for
  /// every neighbour (some may be down too), and starts with the next world_state.
  bool rejoin{false};
  /// Evaluation of a frozen learned policy: greedy, no experience sent (swarm eval).
  bool frozen{false};
};

/// One robot's agent on a participant that it may share with other robots' agents of the same
/// process (robot_agent/agent_host_node.hpp): every endpoint above is the robot's own.
class AgentNode {
 public:
  /// Builds the robot's agent and policy (seeded from the run seed and the robot id, as in
  /// process), its endpoints on `participant` (which must outlive the node) and declares its
  /// command writer's identity. Throws on DDS errors and on a policy that cannot be made.
  AgentNode(const core::config::RunConfig& config, const wire::Participant& participant,
            const AgentNodeOptions& options);
  ~AgentNode();
  AgentNode(const AgentNode&) = delete;
  AgentNode& operator=(const AgentNode&) = delete;

  /// Runs until the world announces the end of the run (exit code 0) or the orchestrator sends
  /// STOP (0). Returns 3 if the readiness barrier times out. Throws on DDS errors. Blocks: one
  /// thread per node.
  int Run();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace swarm::robot_agent
