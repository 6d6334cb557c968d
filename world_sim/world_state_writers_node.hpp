#pragma once
/// The world's swarm/world_state writers (world_node.hpp; issue 23, the shard):
/// - the whole snapshot, in the default partition: the orchestrator's monitor, the learner,
///   observers (`swarm topics echo`) and, in a run that is not sharded, every agent process;
/// - in a sharded run (core/formation/world_shard.hpp, ShardsWorldState: consensus, several
///   robots per process), one writer per agent process in its partition
///   (wire::WorldShardPartition of its first robot), each carrying that process's FormationShard: its robots and their
///   in-neighbours. An agent process of 128 robots in 16 formations of 8 at 1024 robots gets
///   128 of the 1152 bodies instead of all of them.
/// Each writer declares its role (idl/provenance.hpp: `world_state`, `world_state_<i>`).

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"
#include "idl/entities.hpp"
#include "idl/formation_convert.hpp"
#include "swarm.h"

namespace swarm::world_sim {

class WorldStateWriters {
 public:
  /// Writers on `participant` for the run `config` (its policy decides the shards, its
  /// deployment the agent processes); identities declared in `identities`. `publisher` is the
  /// world's default-partition publisher. Throws on DDS errors or an unwritable identity file.
  WorldStateWriters(const wire::Participant& participant, const wire::Publisher& publisher,
                    const wire::Topic<swarm_wire_WorldState>& topic,
                    const core::config::RunConfig& config,
                    const core::formation::ScenarioLayout& layout,
                    const std::filesystem::path& identities);

  /// Fills every message (the whole one, each shard) from `snapshot`, announcing `phase`.
  void Fill(const core::formation::WorldSnapshot& snapshot, std::uint8_t phase);
  /// After Fill: robot `robot_id` flagged held in every message that carries it.
  void MarkHeld(int robot_id);
  /// Writes every message as filled.
  void Write() const;

  /// True when the whole snapshot's writer has matched `whole_readers` readers and every shard
  /// writer its agent process's reader.
  bool Matched(std::uint32_t whole_readers) const;
  /// Readers matched over every writer (one per agent process and the monitor when all is
  /// matched).
  std::uint32_t MatchedReaders() const;
  /// Waits until every matched reader of every writer acknowledged, at most `timeout` in all.
  void WaitForAcks(std::chrono::nanoseconds timeout) const;
  /// Agent processes that get a shard (0: not sharded).
  std::size_t Shards() const { return shards_.size(); }

 private:
  struct Shard {
    Shard(const wire::Participant& participant, const wire::Topic<swarm_wire_WorldState>& topic,
          int first, std::vector<int> ids);
    int first_robot;
    std::vector<int> bodies;  // FormationShard, ascending
    wire::Publisher publisher;
    wire::Writer<swarm_wire_WorldState> writer;
    wire::WorldStateMessage msg;
  };

  wire::Writer<swarm_wire_WorldState> whole_;
  wire::WorldStateMessage whole_msg_;
  std::vector<std::unique_ptr<Shard>> shards_;
};

}  // namespace swarm::world_sim
