#include "world_sim/world_state_writers_node.hpp"

#include <algorithm>
#include <utility>

#include "core/formation/world_shard.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/topic_names.hpp"
#include "world_sim/progress_view.hpp"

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
    : whole_(publisher, topic, wire::WorldStateQos()),
      progress_publisher_(participant, {wire::kWorldProgressPartition}),
      progress_(progress_publisher_, topic, wire::WorldStateQos()) {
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

void WorldStateWriters::Fill(const cf::WorldSnapshot& snapshot, std::uint8_t phase,
                             std::span<const int> unresponsive) {
  // A reader that matches after this tick's Fill gets the next tick.
  whole_filled_ = shards_.empty() || whole_.Matched() > 0;
  if (whole_filled_) whole_msg_.Fill(snapshot, phase);
  for (const auto& s : shards_) s->msg.FillShard(snapshot, phase, s->bodies);
  ProgressViewRobots(snapshot, unresponsive, &held_);
  progress_msg_.FillShard(snapshot, phase, held_);
  for (int id : unresponsive) {
    if (whole_filled_) whole_msg_.MarkHeld(id);
    for (const auto& s : shards_) s->msg.MarkHeld(id);
    progress_msg_.MarkHeld(id);
  }
}

void WorldStateWriters::Write() const {
  // Shards and the whole snapshot first: they are what the agents wait for; the monitor's
  // progress view trails.
  for (const auto& s : shards_) s->writer.Write(s->msg.msg());
  if (whole_filled_) whole_.Write(whole_msg_.msg());
  progress_.Write(progress_msg_.msg());
}

bool WorldStateWriters::Matched(std::uint32_t whole_readers) const {
  return whole_.Matched() >= whole_readers && progress_.Matched() >= 1 &&
         std::all_of(shards_.begin(), shards_.end(),
                     [](const auto& s) { return s->writer.Matched() >= 1; });
}

std::uint32_t WorldStateWriters::MatchedReaders() const {
  std::uint32_t n = whole_.Matched() + progress_.Matched();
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
  progress_.WaitForAcks(left());
}

}  // namespace swarm::world_sim
