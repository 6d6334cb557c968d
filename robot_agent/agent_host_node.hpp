#pragma once
/// One swarm-agent process: the agents of K consecutive robots (deployment.robots_per_process,
/// core/config/run_config.hpp) on one DDS participant.
///
/// Each robot keeps everything it has in a process of its own (robot_agent/agent_node.hpp): its
/// RobotAgent with its policy and seeds, its publishers and subscribers (its own partition for
/// command and agent_state), its world_state, run_control and policy readers and its thread.
/// Only the participant is shared, which is what discovery pays for (DDS.md: participants
/// multiply the cost). The neighbour exchange between two robots of one process still goes
/// through DDS: Cyclone hands a sample to the readers of its own process directly and sends it
/// over the network only to the other processes. A world_state sample reaches the process once
/// and all its robots' readers from there.
///
/// Failure is per process: a robot whose loop throws takes the whole process down (exit 1), so
/// the supervisor restarts it with all its robots, which rejoin together.

#include <cstdint>
#include <filesystem>

#include "core/config/run_config.hpp"

namespace swarm::robot_agent {

struct AgentHostOptions {
  int domain_id{0};
  std::uint64_t run_id{0};
  std::filesystem::path identities;  ///< the run's identity folder (idl/provenance.hpp)
  int first_robot{0};                ///< robots first_robot .. first_robot + robot_count - 1
  int robot_count{1};
  bool rejoin{false};  ///< AgentNodeOptions::rejoin, for every robot of the process
  bool frozen{false};  ///< AgentNodeOptions::frozen, for every robot of the process
};

/// Builds every robot's node (in robot order), then runs each on a thread of its own until all
/// have ended. Returns 0 when every robot ended normally, 3 when a robot's readiness barrier
/// timed out. Throws std::invalid_argument for robots outside the scenario, and what AgentNode
/// throws while the nodes are built.
int RunAgentHost(const core::config::RunConfig& config, const AgentHostOptions& options);

}  // namespace swarm::robot_agent
