#pragma once
/// The world process over DDS (exe swarm-world): owns the World, runs the tick protocol of
/// DESIGN.md section 3 and writes trajectories.csv, episodes.csv and logs/world_stats.json.
///
/// Endpoints (kept few, DDS.md: discovery cost grows with endpoints): the swarm/world_state
/// writers (world_sim/world_state_writers_node.hpp: the whole snapshot, and in a sharded run one
/// shard writer per agent process) and two readers (swarm/command in every robot's partition,
/// swarm/run_control in the default partition).
///
/// Phases (RunWorldNode reads top to bottom, world_node.cpp): recover (a restarted world's
/// episode and counters), await readiness, open the result files, then per episode: reset, and
/// per tick publish world_state(k), await the commands (the tick barrier), step and check
/// liveness, pace (realtime only), record; commit the episode (its files and counters); finish
/// (the run-end sample and the whole-run figures).
///
/// Readiness barrier (idl/readiness.hpp): ticking starts only when the world_state writers have
/// matched every agent process's reader (one per process, robot_agent/agent_host_node.hpp; its
/// shard writer's in a sharded run) and the orchestrator's monitor, the command reader has
/// matched every agent process's writer (one per process), every robot has been announced by a
/// tick = -1 command batch of its process (sent once the process's endpoints are matched) and
/// the orchestrator's START has arrived. If that does not happen within
/// runtime.discovery_timeout_s the node fails with a message naming the missing robots.
///
/// Commands: one swarm/command sample per agent process and tick carries the commands of all its
/// robots (idl/formation_convert.hpp, CommandBatch), taken only from that process's writer and
/// only for its robots (idl/provenance.hpp, TrustedCommandWriters; a batch naming a robot of
/// another process is refused whole and counted foreign). Everything downstream (the barrier,
/// the held commands, the liveness rule, decisions.csv) still goes robot by robot.
///
/// Lockstep (the tick barrier, idl/tick_barrier.hpp): after writing world_state(k) the world
/// waits up to runtime.command_timeout_ms for command(k) of every live robot; a missing one is
/// held (World::Step: safe hold) and counted, never waited on forever. The deadline of each kind
/// of tick is world_sim/command_deadline.hpp.
///
/// Waking: while the world waits for command(k), a listener on the command reader takes the
/// batches on Cyclone's receive thread as they come and wakes the loop once every live robot's
/// command is in (a guard condition), not once per batch; run_control (STOP) wakes it too.
///
/// Resend: while a live robot's command(k) is missing, world_state(k) is written again every
/// resend interval (50 ms, longer for slow ticks: idl/resend_clock.hpp). Under packet loss
/// Cyclone 0.10 sometimes left a lost sample unrepaired until the writer
/// wrote again (seen at 1 % loss: an agent got world_state(k) and (k+1) together, 1 s late, so
/// tick k was held); a fresh write repairs it. Agents answer a (episode, tick) once, so a resend
/// changes no result (robot_agent/agent_host_node.hpp resends its own samples the same way).
///
/// Liveness: a robot that sent nothing at all (no command, not even a late one) for 2 ticks in a
/// row is unresponsive: the barrier stops waiting for it, it stays in safe hold and world_state
/// flags it `held`, so its neighbours do not wait for its agent_state either and the orchestrator
/// can kill and restart a hung agent. Any sample from it (a late command, the readiness
/// announcement of a restarted agent) makes it live again, and the next tick waits for it.
///
/// Streaming and recovery: trajectories.csv, episodes.csv, logs/episode_times.csv and
/// logs/world_stats.json are written after every episode (world_sim/result_files.hpp). Started
/// with `recover`, the world continues at the first episode missing from episodes.csv, drops the
/// partial rows of later ones, keeps the counters of logs/world_stats.json and skips the
/// readiness announcements (the agents made them to the world that died); an episode cut short by
/// a crash or STOP is played again (episodes are seeded) or not at all.
///
/// Real-time: world_state(k) goes out every 1 / tick_hz seconds (idl/realtime_clock.hpp) and
/// whatever commands arrived by the next tick time are used. A tick that starts half a period
/// late or more (an overrun: a stall, a long wait) restarts the schedule, so the ticks after it
/// still wait a period for their commands; the overruns are logged at the end. With a learned
/// policy in sync mode the tick-0 commands of an episode may wait up to learning.sync_timeout_s,
/// as in lockstep: the agents first wait for the model version of the episode
/// (learner/learner.hpp); the tick after that wait is an overrun.

#include <cstdint>
#include <filesystem>

#include "core/config/run_config.hpp"

namespace swarm::world_sim {

struct WorldNodeOptions {
  int domain_id{0};                ///< DDS domain claimed by the orchestrator
  std::uint64_t run_id{0};         ///< stamped into every sample; others' samples are dropped
  std::filesystem::path out_dir;   ///< run folder (must exist)
  /// The run's identity folder (idl/provenance.hpp): whose samples to accept.
  std::filesystem::path identities;
  std::int64_t launch_unix_ns{0};  ///< when the orchestrator started launching (0 = now)
  /// First episode to run (a resumed run continues where its checkpoint left off).
  int first_episode{0};
  /// Append to trajectories.csv and episodes.csv instead of writing them anew.
  bool append{false};
  /// Restarted after a crash: see "Streaming and recovery" above.
  bool recover{false};
};

/// Runs the whole run. Returns the process exit code: 0 done, 3 discovery timeout, 4 stopped by
/// the orchestrator before the end. Throws on DDS or I/O errors.
int RunWorldNode(const core::config::RunConfig& config, const WorldNodeOptions& options);

}  // namespace swarm::world_sim
