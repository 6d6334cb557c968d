#include "idl/world_state_filter.hpp"

#include <utility>

#include "idl/formation_convert.hpp"

namespace swarm::wire {

namespace cf = core::formation;

WorldStateFilter::WorldStateFilter(const RunShape& shape, std::uint64_t run_id,
                                   const std::filesystem::path& identities)
    : shape_(shape), run_id_(run_id), world_(IdentityFile(identities, "world_state")) {}

std::optional<cf::WorldSnapshot> WorldStateFilter::Accept(dds_entity_t reader,
                                                          const swarm_wire_WorldState& m,
                                                          const dds_sample_info_t& info) {
  if (m.run_id != run_id_) return std::nullopt;
  Checked<cf::WorldSnapshot> s = FromWire(m, shape_);
  if (!s.ok()) {
    drops_.Drop(s.rejection());
    return std::nullopt;
  }
  if (!world_.Accept(reader, info.publication_handle)) {
    drops_.DropForeign("world_state");
    return std::nullopt;
  }
  return std::move(s.value());
}

bool WorldStateFilter::TakeWorldChanged() { return world_.TakeReplaced(); }

}  // namespace swarm::wire
