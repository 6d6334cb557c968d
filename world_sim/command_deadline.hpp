#pragma once
/// How long the world waits for the commands of a tick (world_sim/world_node.hpp): the deadline
/// of the tick barrier (idl/tick_barrier.hpp), from when world_state(k) went out.
///
///   a recovered world's first tick       published + runtime.discovery_timeout_s (the agents
///                                         match the new world first)
///   tick 0 of an episode in sync learning published + learning.sync_timeout_s, in lockstep and
///                                         in realtime alike (the agents first wait for the
///                                         episode's model; learner/learner.hpp)
///   any other tick, lockstep              published + runtime.command_timeout_ms
///   any other tick, realtime              the next slot of the realtime clock
///                                         (idl/realtime_clock.hpp)
///
/// The barrier ends earlier once every live robot's command is in.

#include <chrono>

namespace swarm::world_sim {

struct CommandWaits {
  using Duration = std::chrono::steady_clock::duration;
  Duration command_timeout{};    ///< runtime.command_timeout_ms
  Duration model_timeout{};      ///< learning.sync_timeout_s
  Duration discovery_timeout{};  ///< runtime.discovery_timeout_s
  bool realtime{false};          ///< runtime.mode realtime
  bool sync_learning{false};     ///< a learned policy with learning.mode sync
};

/// The deadline of tick `tick` (0 = an episode's first) published at `published`; `slot` is the
/// realtime clock's deadline for it (ignored in lockstep); `first_after_recovery`: the first
/// tick of a world restarted with `recover`.
inline std::chrono::steady_clock::time_point CommandDeadline(
    const CommandWaits& w, std::chrono::steady_clock::time_point published,
    std::chrono::steady_clock::time_point slot, int tick, bool first_after_recovery) {
  if (first_after_recovery) return published + w.discovery_timeout;
  if (w.sync_learning && tick == 0) return published + w.model_timeout;
  return w.realtime ? slot : published + w.command_timeout;
}

}  // namespace swarm::world_sim
