#pragma once
/// The world's swarm/world_state writers (world_node.hpp; issue 23, the shard):
/// - the whole snapshot, in the default partition: the learner, observers (`swarm topics
///   echo`), the orchestrator's live view (`--watch`) and, in a run that is not sharded, every
///   agent process. In a sharded run it is filled and written only while some reader is
///   matched (none in a plain run: a 1024-robot snapshot is about 100 kB a tick);
/// - in a sharded run (core/formation/world_shard.hpp, ShardsWorldState: consensus, several
///   robots per process), one writer per agent process in its partition
///   (wire::WorldShardPartition of its first robot), each carrying that process's
///   FormationShard: its robots and their in-neighbours. An agent process of 128 robots in 16 formations of 8 at 1024 robots gets
///   128 of the 1152 bodies instead of all of them;
/// - the progress view, in partition wire::kWorldProgressPartition, for the orchestrator's
///   monitor: the header and the bodies and outcomes of the robots flagged held
///   (world_sim/progress_view.hpp), nothing of the others. Written last, after every agent's
///   copy.
/// Each writer except the progress one declares its role (idl/provenance.hpp: `world_state`,
/// `world_state_<i>`).

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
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

  /// Fills every message (the whole one if it has readers or the run is not sharded, each
  /// shard, the progress view) from `snapshot`, announcing `phase`, with the robots
  /// `unresponsive` (ascending ids) flagged held in every message that carries them (the world
  /// knows their agents are not answering, so nobody waits for them at this tick).
  void Fill(const core::formation::WorldSnapshot& snapshot, std::uint8_t phase,
            std::span<const int> unresponsive = {});
  /// Writes every message as filled: the shards, the whole snapshot, then the progress view.
  void Write() const;

  /// True when the whole snapshot's writer has matched `whole_readers` readers, every shard
  /// writer its agent process's reader and the progress writer the orchestrator's monitor.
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
  bool whole_filled_{false};  ///< the whole snapshot is written at this tick
  std::vector<std::unique_ptr<Shard>> shards_;
  wire::Publisher progress_publisher_;
  wire::Writer<swarm_wire_WorldState> progress_;
  wire::WorldStateMessage progress_msg_;
  std::vector<int> held_;  ///< the progress view's robots (Fill's scratch)
};

}  // namespace swarm::world_sim
