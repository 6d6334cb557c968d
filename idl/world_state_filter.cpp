#include "idl/world_state_filter.hpp"

#include <cmath>

#include "idl/formation_convert.hpp"

namespace swarm::wire {

namespace cf = core::formation;

WorldStateFilter::WorldStateFilter(const cf::ScenarioLayout& layout, std::uint64_t run_id,
                                   const std::filesystem::path& identities)
    : bodies_(layout.BodyCount()),
      robots_(layout.robot_count),
      run_id_(run_id),
      world_(IdentityFile(identities, "world_state")) {}

bool WorldStateFilter::WellFormed(const swarm_wire_WorldState& m) const {
  if (m.phase != swarm_wire_kPhaseTick && m.phase != swarm_wire_kPhaseRunEnd) return false;
  if (m.end > static_cast<std::uint8_t>(cf::EpisodeEnd::kTimeout)) return false;
  if (m.tick < 0 || m.episode < 0) return false;
  if (m.bodies._length != static_cast<std::uint32_t>(bodies_) ||
      m.robots._length != static_cast<std::uint32_t>(robots_)) {
    return false;
  }
  for (std::uint32_t i = 0; i < m.bodies._length; ++i) {
    const swarm_wire_BodyState& b = m.bodies._buffer[i];
    if (b.id != i) return false;
    for (double x : {b.px, b.py, b.vx, b.vy, b.heading, b.radius}) {
      if (!std::isfinite(x)) return false;
    }
  }
  for (std::uint32_t i = 0; i < m.robots._length; ++i) {
    if (m.robots._buffer[i].robot_id != i || !std::isfinite(m.robots._buffer[i].reward)) {
      return false;
    }
  }
  return true;
}

std::optional<cf::WorldSnapshot> WorldStateFilter::Accept(dds_entity_t reader,
                                                          const swarm_wire_WorldState& m,
                                                          const dds_sample_info_t& info) {
  if (m.run_id != run_id_) return std::nullopt;
  if (!WellFormed(m)) {
    ++malformed_;
    return std::nullopt;
  }
  if (!world_.Accept(reader, info.publication_handle)) return std::nullopt;
  return FromWire(m);
}

bool WorldStateFilter::TakeWorldChanged() { return world_.TakeReplaced(); }

}  // namespace swarm::wire
