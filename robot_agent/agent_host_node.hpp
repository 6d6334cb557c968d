#pragma once
/// One swarm-agent process: the agents of K consecutive robots (deployment.robots_per_process,
/// core/config/run_config.hpp) on one DDS participant, run by one loop on one thread.
///
/// Each robot keeps its own logic, policy and seeds (robot_agent/robot_agent.hpp) and its own
/// agent_state and experience endpoints (robot_agent/robot_link_node.hpp). Its commands go out in
/// the process's one swarm/command sample per tick (idl/formation_convert.hpp, CommandBatch:
/// keyed by the process's first robot, role `command_<first robot>`, idl/provenance.hpp). The
/// consensus exchange goes through DDS between robots of different processes only: within a
/// process the loop hands each robot's agent_state(k) to its local in-neighbours in memory
/// (RobotLink::Offer; the same value and rule as over DDS).
/// What the robots only read is the process's: one swarm/world_state reader (a snapshot is taken
/// and checked once per process, not once per robot; in a sharded run only the process's shard,
/// core/formation/world_shard.hpp, in its partition wire::WorldShardPartition(first robot)), one
/// swarm/run_control reader and, for a learned policy, one swarm/policy reader.
///
/// Phases (AgentHost::Run): the readiness wait (idl/readiness.hpp: once the world's endpoints
/// and every robot's are matched, one tick -1 batch announces all the robots), then per
/// world_state: close the episodes it ends, take the models, and answer a new tick; at the end
/// drain the experience and report. The ticks end on
/// the world's run-end sample or on STOP, whichever comes first, in any phase of a tick: STOP
/// also ends the wait for neighbour states and for a model (a neighbour process that took STOP
/// first never answers the tick, a stopping learner publishes no model, and at an episode's
/// tick 0 in sync learning both waits are learning.sync_timeout_s).
///
/// Tick k (the lockstep of docs/architecture.md): on world_state(k), every robot's
/// agent_state(k) is made (written for other processes, offered to this one's), then each
/// robot's in-neighbour states are gathered and its command(k) computed as soon as its states
/// are in (at most runtime.neighbour_timeout_ms, or in sync learning the model timeout at tick
/// 0); once every robot has its command, the batch of all of them is written. The world needs
/// all of them before it steps, and neighbour_timeout_ms < command_timeout_ms, so writing them
/// together delays no command past the world's deadline. Writing all states before waiting for
/// any keeps the exchange free of waits in a cycle.
/// Both waits, for the neighbour states and for the next world_state, keep the clock of the tick
/// barrier (idl/tick_barrier.hpp): while the answer to the newest tick is unacknowledged by a
/// newer tick, every resend interval of silence writes it again (world_node.hpp, "Resend").
///
/// Where a tick runs: on the thread that delivers its samples. The world_state and agent_state
/// readers have listeners (wire::DataListener) that advance the tick on Cyclone's receive
/// thread as soon as a sample comes in: the answer is computed and written there, with no hop to
/// the loop's thread (docs/benchmarks.md, "The tick and the transport": a one-robot process
/// woke its loop once for world_state and up to 3 times for the neighbour states of every
/// tick). The loop's thread keeps the clock (the neighbour deadline, resends), holds an
/// episode's first tick for its models, and takes what a listener could not (it holds the
/// ticking state's mutex then: the listener never waits for it, it raises a guard condition that
/// wakes the loop instead). The order and the rule of every step are the same on either thread.
///
/// Writes: one command sample per tick; a process of several robots batches its writes
/// (idl/cyclone_config.hpp, WithBatchedWrites: its robots' agent_state samples), and the
/// process's writers are flushed after every listener call and before every wait of the loop,
/// so nothing written waits.
///
/// Learning (robot_agent/learning_link_node.hpp): in sync mode the loop holds the first tick of
/// episode e until every robot holds version RequiredVersion(e) (at most
/// learning.sync_timeout_s from the tick's arrival); in async mode it installs whatever arrives.
///
/// Failure is per process: a robot whose logic throws (on either thread) takes the whole process
/// down (exit 1), so the supervisor restarts it with all its robots, which rejoin together.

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
  /// A restarted process joins a running world: it waits only for the world's endpoints, not
  /// for every neighbour (some may be down too), and starts with the next world_state.
  bool rejoin{false};
  /// Evaluation of a frozen learned policy: greedy, no experience sent (swarm eval).
  bool frozen{false};
  /// A resumed run (`swarm run --resume`): the run's training checkpoint, whose agents' updates
  /// the robots absorb (robot_agent/learning_link_node.hpp, ResumeLocalUpdates); ignored with
  /// rejoin.
  std::filesystem::path resume_from;
  /// Where to record the newest tick answered (idl/files/agent_progress.hpp); empty: nowhere.
  std::filesystem::path progress;
};

/// Builds every robot (in robot order) and runs the loop until the world announces the end of
/// the run or the orchestrator sends STOP (returns 0). Returns 3 when the readiness barrier
/// times out. Throws std::invalid_argument for robots outside the scenario, and on DDS errors.
int RunAgentHost(const core::config::RunConfig& config, const AgentHostOptions& options);

}  // namespace swarm::robot_agent
