#pragma once
/// QoS of every swarm topic (DESIGN.md section 3), spelled out in one place. Readers and writers
/// of a topic use the same profile, so requested/offered QoS always match.

#include <chrono>
#include <cstdint>

#include "idl/entities.hpp"
#include "idl/topic_names.hpp"
#include "swarm.h"  // idlc-generated wire types (build tree)

namespace swarm::wire {

/// The lockstep samples of a tick (world_state, agent_state, command) are written again every
/// kResendAfter while their answer is missing (world_sim/world_node.hpp, "Resend"): under packet
/// loss Cyclone 0.10 sometimes repaired a lost sample only when its writer wrote again. Typical
/// repairs take 10-40 ms here with the small-run heartbeat settings (idl/cyclone_config.cpp).
inline constexpr auto kResendAfter = std::chrono::milliseconds(50);

/// swarm/world_state: reliable, volatile, keep-last 2 (one tick in flight plus the next).
Qos WorldStateQos();
/// The orchestrator's progress view of world_state: best-effort keep-last 1 (it must never
/// slow the world down; a reliable writer matches a best-effort reader).
Qos WorldStateMonitorQos();
/// swarm/agent_state: reliable, volatile, keep-last 2 per robot instance.
Qos AgentStateQos();
/// swarm/command: reliable, volatile, keep-last 2 per agent-process instance (a tick's batch
/// and the next).
Qos CommandQos();
/// swarm/experience: reliable, keep-all (the learner must see every transition), and a writer
/// that never blocks: when its history is full of unacknowledged batches, dds_write fails at once
/// with a timeout and the agent keeps the batch for the next tick instead of stalling the tick.
Qos ExperienceQos();
/// swarm/policy: reliable, transient-local, keep-last 1 per model (late joiners get the latest).
Qos PolicyQos();
/// The agents' swarm/policy reader: PolicyQos with keep-last 16 per model. The reader's history
/// holds every writer's samples of a model id together, so with depth 1 one outsider's sample
/// (refused later, idl/provenance.hpp) could push the learner's version out before it is taken.
Qos PolicyReaderQos();
/// swarm/run_control: reliable, transient-local, keep-last 1 (a restarted agent reads it).
Qos RunControlQos();
/// The world's, the agents' and the learner's swarm/run_control readers: RunControlQos with
/// keep-last 16. The topic has one instance, so with depth 1 one outsider's sample (refused
/// later, idl/provenance.hpp, RunControlWatch) could push the orchestrator's START out before the
/// process first took it, and the process would wait for START until discovery timed out.
Qos RunControlReaderQos();

/// The topics every node creates, each with its name, wire type and QoS from this file.
inline Topic<swarm_wire_WorldState> WorldStateTopic(const Participant& participant) {
  return {participant, kWorldStateTopic, &swarm_wire_WorldState_desc, WorldStateQos()};
}
inline Topic<swarm_wire_AgentState> AgentStateTopic(const Participant& participant) {
  return {participant, kAgentStateTopic, &swarm_wire_AgentState_desc, AgentStateQos()};
}
inline Topic<swarm_wire_CommandBatch> CommandTopic(const Participant& participant) {
  return {participant, kCommandTopic, &swarm_wire_CommandBatch_desc, CommandQos()};
}
inline Topic<swarm_wire_Experience> ExperienceTopic(const Participant& participant) {
  return {participant, kExperienceTopic, &swarm_wire_Experience_desc, ExperienceQos()};
}
inline Topic<swarm_wire_Policy> PolicyTopic(const Participant& participant) {
  return {participant, kPolicyTopic, &swarm_wire_Policy_desc, PolicyQos()};
}
inline Topic<swarm_wire_RunControl> RunControlTopic(const Participant& participant) {
  return {participant, kRunControlTopic, &swarm_wire_RunControl_desc, RunControlQos()};
}

}  // namespace swarm::wire
