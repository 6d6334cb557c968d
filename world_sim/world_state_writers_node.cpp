#include "world_sim/world_state_writers_node.hpp"

#include <algorithm>
#include <utility>

#include "core/formation/world_shard.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/topic_names.hpp"

namespace swarm::world_sim {

namespace cf = core::formation;

WorldStateWriters::Shard::Shard(const wire::Participant& participant,
                                const wire::Topic<swarm_wire_WorldState>& topic, int first,
                                std::vector<int> ids)
    : first_robot(first),
      bodies(std::move(ids)),
      publisher(participant, {wire::WorldShardPartition(first)}),
      writer(publisher, topic, wire::WorldStateQos()) {}

WorldStateWriters::WorldStateWriters(const wire::Participant& participant,
                                     const wire::Publisher& publisher,
                                     const wire::Topic<swarm_wire_WorldState>& topic,
                                     const core::config::RunConfig& config,
                                     const cf::ScenarioLayout& layout,
                                     const std::filesystem::path& identities)
    : whole_(publisher, topic, wire::WorldStateQos()) {
  wire::DeclareIdentity(wire::IdentityFile(identities, "world_state"), whole_.get());
  if (!cf::ShardsWorldState(config)) return;
  for (const core::config::RobotRange& range :
       core::config::AgentProcessRanges(layout.robot_count, config.deployment)) {
    shards_.push_back(std::make_unique<Shard>(
        participant, topic, range.first_robot,
        cf::FormationShard(layout, range.first_robot, range.robot_count)));
    wire::DeclareIdentity(wire::IdentityFile(identities, wire::WorldShardRole(range.first_robot)),
                          shards_.back()->writer.get());
  }
}

void WorldStateWriters::Fill(const cf::WorldSnapshot& snapshot, std::uint8_t phase) {
  whole_msg_.Fill(snapshot, phase);
  for (const auto& s : shards_) s->msg.FillShard(snapshot, phase, s->bodies);
}

void WorldStateWriters::MarkHeld(int robot_id) {
  whole_msg_.MarkHeld(robot_id);
  for (const auto& s : shards_) s->msg.MarkHeld(robot_id);
}

void WorldStateWriters::Write() const {
  // Shards first: they are what the agents wait for; the monitor's copy can trail.
  for (const auto& s : shards_) s->writer.Write(s->msg.msg());
  whole_.Write(whole_msg_.msg());
}

bool WorldStateWriters::Matched(std::uint32_t whole_readers) const {
  return whole_.Matched() >= whole_readers &&
         std::all_of(shards_.begin(), shards_.end(),
                     [](const auto& s) { return s->writer.Matched() >= 1; });
}

std::uint32_t WorldStateWriters::MatchedReaders() const {
  std::uint32_t n = whole_.Matched();
  for (const auto& s : shards_) n += s->writer.Matched();
  return n;
}

void WorldStateWriters::WaitForAcks(std::chrono::nanoseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const auto left = [&] {
    return std::max(std::chrono::nanoseconds::zero(),
                    std::chrono::duration_cast<std::chrono::nanoseconds>(
                        deadline - std::chrono::steady_clock::now()));
  };
  for (const auto& s : shards_) s->writer.WaitForAcks(left());
  whole_.WaitForAcks(left());
}

}  // namespace swarm::world_sim
