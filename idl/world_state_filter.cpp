#include "idl/world_state_filter.hpp"

#include <utility>

#include "idl/formation_convert.hpp"

namespace swarm::wire {

namespace cf = core::formation;

WorldStateFilter::WorldStateFilter(const RunShape& shape, std::uint64_t run_id,
                                   const std::filesystem::path& identities,
                                   std::optional<WorldShardView> shard)
    : shape_(shape),
      run_id_(run_id),
      shard_(std::move(shard)),
      world_(IdentityFile(identities,
                          shard_ ? WorldShardRole(shard_->first_robot) : "world_state")) {}

std::optional<cf::WorldSnapshot> WorldStateFilter::Accept(dds_entity_t reader,
                                                          const swarm_wire_WorldState& m,
                                                          const dds_sample_info_t& info) {
  if (m.run_id != run_id_) return std::nullopt;
  Checked<cf::WorldSnapshot> s =
      shard_ ? FromWireShard(m, shape_, *shard_->layout, shard_->bodies) : FromWire(m, shape_);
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
