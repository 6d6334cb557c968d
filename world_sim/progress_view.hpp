#pragma once
/// The robots the world's progress view of world_state carries (world_sim/
/// world_state_writers_node.hpp, partition wire::kWorldProgressPartition): what the
/// orchestrator's monitor needs of a tick besides the header, the robots that are held. A
/// robot is held when the world's last step held it (its command was missing: RobotStatus::held)
/// or the world flags it at this tick as not answering (world_node.hpp, "Liveness"). The
/// monitor takes a robot the view does not carry as not held.

#include <span>
#include <vector>

#include "core/formation/types.hpp"

namespace swarm::world_sim {

/// Robot ids, ascending, held in `snapshot` or in `unresponsive` (ascending robot ids of the
/// snapshot); written into `out` (cleared first, so a caller can reuse its buffer every tick).
void ProgressViewRobots(const core::formation::WorldSnapshot& snapshot,
                        std::span<const int> unresponsive, std::vector<int>* out);

}  // namespace swarm::world_sim
