#pragma once
/// Topic and partition names of a run (DESIGN.md section 3). No DDS here: the security
/// documents (idl/files/security_documents.hpp) name the same topics.

#include <string>
#include <vector>

namespace swarm::wire {

inline constexpr const char* kWorldStateTopic = "swarm/world_state";
inline constexpr const char* kAgentStateTopic = "swarm/agent_state";
inline constexpr const char* kCommandTopic = "swarm/command";
inline constexpr const char* kExperienceTopic = "swarm/experience";
inline constexpr const char* kPolicyTopic = "swarm/policy";
inline constexpr const char* kRunControlTopic = "swarm/run_control";

/// Partition of robot `robot_id`'s per-robot samples ("swarm.robot.<id>"): its agent_state (read
/// by its graph neighbours only) and its commands (read by the world). One partition per robot is
/// also what lets the DDS Security permissions say "agent i writes robot i only".
inline std::string RobotPartition(int robot_id) {
  return "swarm.robot." + std::to_string(robot_id);
}

/// RobotPartition(0 .. robots - 1).
inline std::vector<std::string> RobotPartitions(int robots) {
  std::vector<std::string> out;
  for (int id = 0; id < robots; ++id) out.push_back(RobotPartition(id));
  return out;
}

/// The permissions-document pattern (fnmatch) of every robot partition.
inline constexpr const char* kAnyRobotPartition = "swarm.robot.*";

/// Partition of the world_state shard of the agent process whose first robot is `first_robot`
/// ("swarm.world.<id>"; core/formation/world_shard.hpp): the world writes each process its
/// shard there, the process reads only there. The whole snapshot stays in the default partition
/// (the orchestrator's monitor, the learner, observers, and every process of an unsharded run).
inline std::string WorldShardPartition(int first_robot) {
  return "swarm.world." + std::to_string(first_robot);
}

/// Partition of the world's progress view of world_state ("swarm.world.progress"): each
/// sample's header (episode, tick, phase, end, counters) and the bodies and outcomes of the
/// robots flagged held, nothing of the others (world_sim/world_state_writers_node.hpp). What the
/// orchestrator's monitor reads every tick (its progress line, episode ends, the hung-agent
/// watch); the whole snapshot only for the live view. Inside kAnyWorldShardPartition's pattern,
/// so the world's grant covers it; no agent reads it.
inline constexpr const char* kWorldProgressPartition = "swarm.world.progress";

/// The permissions-document pattern of every world_state shard partition.
inline constexpr const char* kAnyWorldShardPartition = "swarm.world.*";

}  // namespace swarm::wire
