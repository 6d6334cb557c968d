#pragma once
/// core::formation <-> wire conversion (STYLE.md principle 13). Doubles are copied bit for bit,
/// so a snapshot that crosses DDS is exactly the snapshot the in-process runner passes around
/// (the inproc/DDS equivalence test depends on it).

#include <cstdint>
#include <span>
#include <vector>

#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"
#include "idl/run_shape.hpp"
#include "swarm.h"

namespace swarm::wire {

/// A wire WorldState whose sequences point into owned buffers (valid while this object lives
/// and is not modified).
class WorldStateMessage {
 public:
  /// Fills the message from `snapshot`, announcing `phase` (swarm_wire_kPhaseTick or
  /// swarm_wire_kPhaseRunEnd).
  void Fill(const core::formation::WorldSnapshot& snapshot, std::uint8_t phase);
  /// As Fill, but the message carries only the bodies `shard` names (ascending ids, all in the
  /// snapshot: core/formation/world_shard.hpp) and the outcomes of the robots among them.
  void FillShard(const core::formation::WorldSnapshot& snapshot, std::uint8_t phase,
                 std::span<const int> shard);
  /// After Fill or FillShard: flags robot `robot_id` held (the world knows its agent is not
  /// answering, so nobody waits for it at this tick); a robot the message does not carry is
  /// ignored.
  void MarkHeld(int robot_id);
  const swarm_wire_WorldState& msg() const { return msg_; }

 private:
  void FillHeader(const core::formation::WorldSnapshot& snapshot, std::uint8_t phase);

  std::vector<swarm_wire_BodyState> bodies_;
  std::vector<swarm_wire_RobotOutcome> robots_;
  swarm_wire_WorldState msg_{};
};

/// The core snapshot carried by a wire WorldState, if it fits the run (idl/run_shape.hpp).
/// Refused: shape (not the run's body and robot counts), range (an unknown phase or episode end,
/// a negative tick or episode, a tick sample's episode past the run's, body i or robot i without
/// id i), non_finite (any body value or reward).
Checked<core::formation::WorldSnapshot> FromWire(const swarm_wire_WorldState& msg,
                                                 const RunShape& shape);
/// The snapshot carried by a shard of world_state (WorldStateMessage::FillShard): the message
/// must carry exactly the bodies `shard` names, in its order, and the outcomes of the robots
/// among them; the snapshot has the run's every body and robot, those outside the shard as the
/// placeholders of core/formation/world_shard.hpp. Refused as FromWire above; shape also when
/// the message does not carry exactly the shard (a body or robot more, less or another).
Checked<core::formation::WorldSnapshot> FromWireShard(const swarm_wire_WorldState& msg,
                                                      const RunShape& shape,
                                                      const core::formation::ScenarioLayout& layout,
                                                      std::span<const int> shard);

swarm_wire_AgentState ToWire(const core::formation::AgentState& state, std::uint64_t run_id,
                             int episode);
/// The neighbour state carried by a wire AgentState, if it fits the run. Refused: range (a robot
/// id, episode or tick outside the run's), non_finite (position or velocity). A finite but
/// absurd position (1000 m away) is well formed: only provenance refuses it (robot i's state
/// from robot i's writer only, idl/provenance.hpp).
Checked<core::formation::AgentState> FromWire(const swarm_wire_AgentState& msg,
                                              const RunShape& shape);

/// A swarm/command sample being built: the commands of one agent process for one tick (or its
/// readiness announcement, tick -1), in a buffer it owns (msg() is valid while this object
/// lives and is not modified).
class CommandBatchMessage {
 public:
  /// Starts the batch of the process whose first robot is `first_robot`, for tick `tick` of
  /// `episode` of run `run_id`: no command and no drops yet.
  void Begin(int first_robot, std::uint64_t run_id, int episode, int tick);
  /// Appends a robot's command (robots in ascending id order; its tick is the batch's).
  void Add(const core::formation::Command& command);
  /// Sets the per-reason drop counts (and their total, `dropped_samples`): the samples the
  /// process refused since its last batch, which the world sums into metrics.json.
  void SetDrops(const runfiles::DropCounts& drops);
  const swarm_wire_CommandBatch& msg() const { return msg_; }

 private:
  void Point();

  std::vector<swarm_wire_RobotCommand> commands_;
  swarm_wire_CommandBatch msg_{};
};

/// What a swarm/command sample carries: one agent process's commands of a tick.
struct CommandBatch {
  int first_robot{0};  ///< the key: the process's first robot
  int episode{0};
  int tick{0};  ///< -1: the readiness announcement of the robots named
  std::vector<core::formation::Command> commands;  ///< ascending robot ids; tick as above
  runfiles::DropCounts drops;  ///< what the process refused since its last batch
};

/// The commands carried by a wire CommandBatch, if it fits the run. Refused: range (a first
/// robot or a robot id outside the run's, robot ids not strictly ascending, a tick below -1, an
/// epistemic gate other than -1, 0, 1), non_finite (speed or heading change). Whether the
/// process may speak for the robots it names is provenance's (idl/provenance.hpp,
/// TrustedCommandWriters).
Checked<CommandBatch> FromWire(const swarm_wire_CommandBatch& msg, const RunShape& shape);

}  // namespace swarm::wire
