#pragma once
/// The shard of world_state an agent process receives (issue 23): the bodies and robot outcomes
/// its robots read, instead of the whole snapshot. One rule, shared by the world (which writes
/// each process its shard, world_sim/world_state_writers_node.hpp) and the agent process (which
/// reads it, idl/world_state_filter.hpp).
///
/// What a robot reads from world_state(k), by policy (robot_agent/):
/// - consensus: its own body (Eq. 13's p_i and heading; its agent_state, AgentStateFromSnapshot),
///   its in-neighbours' `held` flags (RobotLink::Answer: whom to wait for) and, at an episode's
///   final snapshot, its in-neighbours' bodies (RobotAgent::EndEpisode). Its in-neighbours'
///   states of tick k come over agent_state, made by their own processes from their own shards.
///   So the shard of a process is its robots and their in-neighbours: a set fixed by the layout,
///   independent of where the bodies are, with no distance bound to derive or to get wrong.
/// - scripted and ORCA: every other body (time to collision, ORCA half-planes over all bodies,
///   robot_agent/policy.cpp, robot_agent/orca_policy.cpp).
/// - learned: the observation's k nearest bodies (core/formation/observation.hpp, no distance
///   bound), and the safety shield and threat gate over every body
///   (core/formation/safety_shield.hpp, core/formation/threat_gate.hpp).
/// Only consensus is sharded, and only when a process hosts several robots
/// (deployment.robots_per_process > 1): with one robot per process the world would write one
/// sample per robot a tick instead of one, which costs more than the bytes it saves at the sizes
/// that run so (formation_no_obstacles with --secure, K = 1: 288 ticks/s sharded against 332
/// whole, one run each). Otherwise every process gets the whole snapshot, as before.
///
/// Outside the shard an agent's snapshot holds placeholders (BodyOutsideShard,
/// RobotOutsideShard): the right ids and kinds (so the snapshot keeps its shape), every number
/// NaN, so nothing outside the shard can pass for a body's state. That alone is not loud (Eq.
/// 13 of a NaN position is a NaN velocity, which CartesianToUnicycle turns into a stand-still
/// command); what shows that no robot reads outside its shard is the equality of every command
/// from the shard and from the whole snapshot over random scenes
/// (tests/robot_agent/world_shard_reads_test.cpp) and the byte equality of DDS and in-process
/// runs (tests/integration/swarm_hosts_test.cpp).

#include <vector>

#include "core/config/run_config.hpp"
#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"

namespace swarm::core::formation {

/// True when policy `kind` reads only what FormationShard holds (consensus); false for the
/// policies that scan every body (see the file comment).
bool ReadsFormationShardOnly(config::PolicyKind kind);

/// True when run `config` is sharded: its policy reads only the formation shard and its
/// deployment packs several robots per agent process (see the file comment).
bool ShardsWorldState(const config::RunConfig& config);

/// Body ids, ascending, that robots first_robot .. first_robot + robot_count - 1 read under a
/// formation-shard policy: themselves and their in-neighbours. All are formation robots, so
/// these are also the robot ids whose outcomes the shard carries. Throws std::invalid_argument
/// if the robots are not all in the layout.
std::vector<int> FormationShard(const ScenarioLayout& layout, int first_robot, int robot_count);

/// The placeholder of body `id` outside a shard: id, kind (a robot below layout.robot_count, an
/// obstacle above), NaN position, velocity, heading and radius.
BodyState BodyOutsideShard(const ScenarioLayout& layout, int id);

/// The placeholder of robot `id`'s outcome outside a shard: NaN reward, every flag false.
RobotStatus RobotOutsideShard(int id);

}  // namespace swarm::core::formation
