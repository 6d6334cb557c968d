#pragma once
/// Which world_state samples a robot agent acts on (issue 8, provenance without security; see
/// idl/provenance.hpp): this run's, well formed, and from the world's writer.
///
/// Well formed: FromWire(WorldState, RunShape) (idl/formation_convert.hpp): the body and robot
/// counts of the scenario, body i with id i, finite numbers, a known phase and episode end.
/// Anything else is dropped and counted by reason, never a crash.
///
/// The world's writer is the one named in the run's `world_state` identity file
/// (idl/provenance.hpp); a restarted world names its new writer there before it writes.
///
/// A sharded process (core/formation/world_shard.hpp) reads its shard: a sample must carry
/// exactly the shard's bodies (FromWireShard), from the writer of the shard's role
/// (`world_state_<first robot>`); the snapshot it yields has the run's shape, placeholders
/// outside the shard.

#include <dds/dds.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"
#include "idl/provenance.hpp"
#include "idl/run_shape.hpp"
#include "swarm.h"

namespace swarm::wire {

/// The shard a process reads: its body ids (FormationShard, ascending), the first robot of the
/// process (its role) and the layout its placeholders come from (must outlive the filter).
struct WorldShardView {
  const core::formation::ScenarioLayout* layout{nullptr};
  int first_robot{0};
  std::vector<int> bodies;
};

class WorldStateFilter {
 public:
  /// The whole snapshot (shard = nullopt) or one shard. `shape` must outlive the filter.
  WorldStateFilter(const RunShape& shape, std::uint64_t run_id,
                   const std::filesystem::path& identities,
                   std::optional<WorldShardView> shard = std::nullopt);

  /// The sample as a snapshot, or nullopt if it is another run's (ignored) or refused (counted).
  std::optional<core::formation::WorldSnapshot> Accept(dds_entity_t reader,
                                                       const swarm_wire_WorldState& m,
                                                       const dds_sample_info_t& info);
  /// True once after a new world writer took over, then false.
  bool TakeWorldChanged();
  /// Samples refused so far, by reason: malformed, or from a writer that is not the world
  /// (foreign).
  const runfiles::DropCounts& Drops() const { return drops_.Counts(); }
  std::uint64_t Dropped() const { return Drops().Total(); }
  std::uint64_t Malformed() const { return Dropped() - Foreign(); }
  std::uint64_t Foreign() const { return Drops()[runfiles::DropReason::kForeign]; }

 private:
  const RunShape& shape_;
  std::uint64_t run_id_;
  std::optional<WorldShardView> shard_;
  TrustedWriter world_;
  SampleDrops drops_{"agent process", "world_state"};
};

}  // namespace swarm::wire
