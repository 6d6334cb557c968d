#pragma once
/// core::formation <-> wire conversion (STYLE.md principle 13). Doubles are copied bit for bit,
/// so a snapshot that crosses DDS is exactly the snapshot the in-process runner passes around
/// (the inproc/DDS equivalence test depends on it).

#include <cstdint>
#include <vector>

#include "core/formation/types.hpp"
#include "swarm.h"

namespace swarm::wire {

/// A wire WorldState whose sequences point into owned buffers (valid while this object lives
/// and is not modified).
class WorldStateMessage {
 public:
  /// Fills the message from `snapshot`, announcing `phase` (swarm_wire_kPhaseTick or
  /// swarm_wire_kPhaseRunEnd).
  void Fill(const core::formation::WorldSnapshot& snapshot, std::uint8_t phase);
  /// After Fill: flags robot `robot_id` held (the world knows its agent is not answering, so
  /// nobody waits for it at this tick); out-of-range ids are ignored.
  void MarkHeld(int robot_id);
  const swarm_wire_WorldState& msg() const { return msg_; }

 private:
  std::vector<swarm_wire_BodyState> bodies_;
  std::vector<swarm_wire_RobotOutcome> robots_;
  swarm_wire_WorldState msg_{};
};

/// The core snapshot carried by a wire WorldState.
core::formation::WorldSnapshot FromWire(const swarm_wire_WorldState& msg);

swarm_wire_AgentState ToWire(const core::formation::AgentState& state, std::uint64_t run_id,
                             int episode);
core::formation::AgentState FromWire(const swarm_wire_AgentState& msg);

swarm_wire_Command ToWire(const core::formation::Command& command, std::uint64_t run_id,
                          int episode);
core::formation::Command FromWire(const swarm_wire_Command& msg);

}  // namespace swarm::wire
