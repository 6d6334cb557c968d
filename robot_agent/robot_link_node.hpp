#pragma once
/// One robot of a swarm-agent process (robot_agent/agent_host_node.hpp): its RobotAgent (Eq.
/// 13-14) with its policy and seeds, and the endpoints that are the robot's own.
///
/// Endpoints (DDS.md: few per robot): its commands go out in the process's one swarm/command
/// sample per tick (robot_agent/agent_host_node.hpp: the host writes the batch of its robots'
/// commands once all have commanded); its own are a swarm/agent_state writer in the robot's
/// partition only if some out-neighbour lives in another process, a swarm/agent_state reader on
/// the partitions of its in-neighbours of other processes (only if it has such), and for a
/// learned policy that is not frozen a swarm/experience writer. The
/// world_state, run_control and policy readers are the process's (one per process, shared by
/// its robots).
///
/// Neighbour exchange: one DDS partition per robot (wire::RobotPartition). Each robot writes its
/// agent_state in its own partition and reads the agent_state partitions of its
/// in-neighbours N_i of other processes only. The restriction is applied at discovery time, so a
/// writer sends only to the readers of its out-neighbours. An in-neighbour of the same process
/// hands its state over in memory (Offer, called by the agent host): the same AgentState value
/// the wire would carry (doubles copied exactly), taken by the same rule (this tick only, once,
/// only if awaited), so the command and the in-process run stay byte-equal; it saves, per local
/// edge and tick, a DDS write, a local delivery and a take (1024 robots in formations of 8: 7168
/// deliveries a tick). A content filter would keep every agent_state flowing to every reader
/// (Cyclone 0.10 filters in the receiving reader), i.e. N^2 samples per tick, and a
/// keyed-topic-per-robot design would multiply the endpoints that discovery has to announce.
///
/// One tick: Answer(snapshot) makes agent_state(k) (State()) and writes it for the remote
/// out-neighbours; the host Offers it to the local in-neighbours; Gather() takes the remote
/// in-neighbours' states that arrived; once all are in (or the tick's wait is over) Command()
/// computes command(k), which the host writes with its other robots'.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"
#include "idl/entities.hpp"
#include "idl/provenance.hpp"
#include "idl/run_shape.hpp"
#include "robot_agent/learning_link_node.hpp"
#include "robot_agent/robot_agent.hpp"
#include "swarm.h"

namespace swarm::robot_agent {

/// The robots of one agent process: ids first .. first + count - 1.
struct HostedRobots {
  int first{0};
  int count{1};
  bool Holds(int robot_id) const { return robot_id >= first && robot_id < first + count; }
};

class RobotLink {
 public:
  /// Builds the robot's agent and policy (seeded from the run seed and the robot id, as in
  /// process; `layout`, the scenario's, shared with the process's other robots) and its
  /// endpoints on `participant`; `publisher` is the process's default-partition
  /// publisher (experience). Declares its writers' identities (agent_state, experience:
  /// idl/provenance.hpp). `shape` (the process's, idl/run_shape.hpp) must outlive
  /// the link. `hosted` are the robots of its process (their states come in memory). Throws on
  /// DDS errors and on a policy that cannot be made.
  RobotLink(const core::config::RunConfig& config,
            const std::shared_ptr<const core::formation::ScenarioLayout>& layout,
            const wire::RunShape& shape, const wire::Participant& participant,
            const wire::Publisher& publisher, std::uint64_t run_id,
            const std::filesystem::path& identities, int robot_id, HostedRobots hosted,
            bool rejoin, bool frozen);

  int RobotId() const { return agent_.RobotId(); }
  RobotAgent& Agent() { return agent_; }
  LearningLink* Learning() { return learning_ ? &*learning_ : nullptr; }
  /// The robot's neighbour reader, or 0 if it has no in-neighbours in another process (for the
  /// process's waitset).
  dds_entity_t NeighbourReader() const;

  /// Its own endpoints are matched: unless `world_only`, the reader and writer of every
  /// neighbour in another process (the process's command writer is the host's to check). Logs
  /// what is missing when `report`.
  bool EndpointsMatched(bool world_only, bool report) const;

  /// Starts tick `snapshot`: makes agent_state(k), writes it for the remote out-neighbours and
  /// notes which in-neighbours to wait for (a neighbour the world flags held is not answering:
  /// nobody waits for its state).
  void Answer(const core::formation::WorldSnapshot& snapshot);
  /// agent_state(k) of the tick given to Answer.
  const core::formation::AgentState& State() const { return state_; }
  /// An in-neighbour's state of episode `episode`: kept if it is of the tick being answered and
  /// awaited and not yet in (how both the local hand-over and Gather take a state).
  void Offer(int episode, const core::formation::AgentState& state);
  /// Takes the remote in-neighbours' states of the tick that arrived. True once all awaited are
  /// in (local ones Offered too).
  /// A state that does not fit the run, or that robot j's own writer did not write
  /// (`agent_state_<j>`), is dropped and counted (Drops()).
  bool Gather();
  /// command(k) for the snapshot given to Answer, from what was gathered (missing neighbours are
  /// left out of Eq. 13), kept for the host's batch (LastCommand). Then collects the learned
  /// policy's experience.
  void Command(const core::formation::WorldSnapshot& snapshot);
  bool Commanded() const { return command_.has_value(); }
  /// The command of the tick given to Answer; requires Commanded().
  const core::formation::Command& LastCommand() const { return *command_; }
  /// Writes this robot's newest agent_state again (the resend rule of world_node.hpp; the
  /// host resends the commands).
  void Resend();

  /// The final snapshot of an episode closes its last transition (once per episode).
  void EndEpisode(const core::formation::WorldSnapshot& final_snapshot);

  /// Neighbour states dropped so far, by reason.
  const runfiles::DropCounts& Drops() const { return neighbour_drops_.Counts(); }

  void Report() const;

 private:
  const wire::RunShape& shape_;
  std::uint64_t run_id_;
  RobotAgent agent_;
  std::vector<int> remote_out_;  // out-neighbours in other processes (read agent_state_out_)
  std::vector<int> remote_in_;   // in-neighbours in other processes (agent_state_in_ reads them)
  wire::Topic<swarm_wire_AgentState> agent_state_topic_;
  wire::Publisher own_publisher_;  // this robot's partition: agent_state
  std::unique_ptr<wire::Writer<swarm_wire_AgentState>> agent_state_out_;
  std::unique_ptr<wire::Subscriber> neighbour_subscriber_;
  std::unique_ptr<wire::Reader<swarm_wire_AgentState>> agent_state_in_;
  wire::TrustedRobotWriters neighbour_writers_;
  wire::SampleDrops neighbour_drops_;
  std::optional<LearningLink> learning_;

  // The tick being answered.
  int episode_{-1};
  int tick_{-1};
  std::vector<int> awaited_;
  std::vector<bool> have_;
  std::vector<core::formation::AgentState> neighbours_;
  core::formation::AgentState state_;
  // The answers to the newest tick: the state written again while no newer tick comes, and the
  // command for the host's batch.
  std::optional<swarm_wire_AgentState> sent_state_;
  std::optional<core::formation::Command> command_;
  int ended_episode_{-1};
  std::uint64_t commands_{0};
  std::uint64_t resends_{0};
};

}  // namespace swarm::robot_agent
