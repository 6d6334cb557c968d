#pragma once
/// Which world_state samples a robot agent acts on (issue 8, provenance without security; see
/// idl/provenance.hpp): this run's, well formed, and from the world's writer.
///
/// Well formed: the body and robot counts of the scenario, body i with id i, finite numbers, a
/// known phase and episode end. Anything else is dropped and counted, never a crash.
///
/// The world's writer is the one named in the run's `world_state` identity file
/// (idl/provenance.hpp); a restarted world names its new writer there before it writes.

#include <dds/dds.h>

#include <cstdint>
#include <filesystem>
#include <optional>

#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"
#include "idl/provenance.hpp"
#include "swarm.h"

namespace swarm::wire {

class WorldStateFilter {
 public:
  WorldStateFilter(const core::formation::ScenarioLayout& layout, std::uint64_t run_id,
                   const std::filesystem::path& identities);

  /// The sample as a snapshot, or nullopt if it is another run's (ignored) or refused (counted).
  std::optional<core::formation::WorldSnapshot> Accept(dds_entity_t reader,
                                                       const swarm_wire_WorldState& m,
                                                       const dds_sample_info_t& info);
  /// True once after a new world writer took over, then false.
  bool TakeWorldChanged();
  /// Samples refused so far: malformed, or from a writer that is not the world.
  std::uint64_t Dropped() const { return malformed_ + world_.Refused(); }
  std::uint64_t Malformed() const { return malformed_; }
  std::uint64_t Foreign() const { return world_.Refused(); }

 private:
  bool WellFormed(const swarm_wire_WorldState& m) const;

  int bodies_;
  int robots_;
  std::uint64_t run_id_;
  TrustedWriter world_;
  std::uint64_t malformed_{0};
};

}  // namespace swarm::wire
