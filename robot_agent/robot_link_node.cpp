#include "robot_agent/robot_link_node.hpp"

#include <spdlog/spdlog.h>

#include <string>

#include "idl/formation_convert.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"

namespace swarm::robot_agent {

namespace {

namespace cf = core::formation;

std::vector<std::string> Partitions(const std::vector<int>& robot_ids) {
  std::vector<std::string> out;
  for (int id : robot_ids) out.push_back(wire::RobotPartition(id));
  return out;
}

// Robots of other processes that read this robot's agent_state (those that list it as an
// in-neighbour).
std::vector<int> RemoteOutNeighbours(const cf::ScenarioLayout& layout, int robot_id,
                                     HostedRobots hosted) {
  std::vector<int> out;
  for (const cf::RobotLayout& r : layout.robots) {
    if (hosted.Holds(r.id)) continue;
    for (const cf::InNeighbour& n : r.in_neighbours) {
      if (n.robot_id == robot_id) out.push_back(r.id);
    }
  }
  return out;
}

std::vector<int> Remote(const std::vector<int>& robot_ids, HostedRobots hosted) {
  std::vector<int> out;
  for (int id : robot_ids) {
    if (!hosted.Holds(id)) out.push_back(id);
  }
  return out;
}

}  // namespace

RobotLink::RobotLink(const core::config::RunConfig& config,
                     const std::shared_ptr<const cf::ScenarioLayout>& layout,
                     const wire::RunShape& shape, const wire::Participant& participant,
                     const wire::Publisher& publisher, std::uint64_t run_id,
                     const std::filesystem::path& identities, int robot_id,
                     HostedRobots hosted, bool rejoin, bool frozen)
    : shape_(shape),
      run_id_(run_id),
      agent_(config.scenario, layout, robot_id, MakePolicy(config.run.policy, config, frozen),
             config.run.seed),
      remote_out_(RemoteOutNeighbours(*layout, robot_id, hosted)),
      remote_in_(Remote(agent_.InNeighbours(), hosted)),
      agent_state_topic_(wire::AgentStateTopic(participant)),
      own_publisher_(participant, Partitions({robot_id})),
      neighbour_writers_(identities, "agent_state", shape.robots),
      neighbour_drops_("agent " + std::to_string(robot_id), "agent_state") {
  if (!remote_out_.empty()) {
    agent_state_out_ = std::make_unique<wire::Writer<swarm_wire_AgentState>>(
        own_publisher_, agent_state_topic_, wire::AgentStateQos());
    wire::DeclareIdentity(
        wire::IdentityFile(identities, wire::RobotRole("agent_state", robot_id)),
        agent_state_out_->get());
  }
  if (!remote_in_.empty()) {
    neighbour_subscriber_ =
        std::make_unique<wire::Subscriber>(participant, Partitions(remote_in_));
    agent_state_in_ = std::make_unique<wire::Reader<swarm_wire_AgentState>>(
        *neighbour_subscriber_, agent_state_topic_, wire::AgentStateQos());
  }
  if (LearnedPolicy* learned = agent_.Learned()) {
    learning_.emplace(config, participant, publisher, identities, robot_id, run_id, rejoin, frozen,
                      learned);
  }
  spdlog::info("agent {}: in-neighbours {} ({} in other processes), out-neighbours in other "
               "processes {}{}{}",
               robot_id, agent_.InNeighbours().size(), remote_in_.size(), remote_out_.size(),
               rejoin ? ", rejoining" : "", learning_ ? ", learned policy" : "");
}

dds_entity_t RobotLink::NeighbourReader() const {
  return agent_state_in_ ? agent_state_in_->get() : 0;
}

bool RobotLink::EndpointsMatched(bool world_only, bool report) const {
  if (world_only) return true;
  const std::size_t in_degree = remote_in_.size();
  const std::size_t out_degree = remote_out_.size();
  const bool matched = (!agent_state_in_ || agent_state_in_->Matched() >= in_degree) &&
                       (!agent_state_out_ || agent_state_out_->Matched() >= out_degree);
  if (report && !matched) {
    spdlog::error("agent {}: neighbour writers {}/{}, neighbour readers {}/{}", RobotId(),
                  agent_state_in_ ? agent_state_in_->Matched() : 0, in_degree,
                  agent_state_out_ ? agent_state_out_->Matched() : 0, out_degree);
  }
  return matched;
}

void RobotLink::Answer(const cf::WorldSnapshot& snapshot) {
  episode_ = snapshot.episode;
  tick_ = snapshot.tick;
  command_.reset();
  sent_state_.reset();
  state_ = AgentStateFromSnapshot(snapshot, RobotId());
  if (agent_state_out_) {
    sent_state_ = wire::ToWire(state_, run_id_, snapshot.episode);
    agent_state_out_->Write(*sent_state_);
  }
  awaited_.clear();
  for (int j : agent_.InNeighbours()) {
    const auto u = static_cast<std::size_t>(j);
    if (u >= snapshot.robots.size() || !snapshot.robots[u].held) awaited_.push_back(j);
  }
  have_.assign(awaited_.size(), false);
  neighbours_.clear();
}

bool RobotLink::Gather() {
  if (agent_state_in_) {
    agent_state_in_->TakeAllWithInfo([&](const swarm_wire_AgentState& m,
                                         const dds_sample_info_t& info) {
      if (m.run_id != run_id_) return;
      wire::Checked<cf::AgentState> state = wire::FromWire(m, shape_);
      if (!state.ok()) {
        neighbour_drops_.Drop(state.rejection());
        return;
      }
      if (!neighbour_writers_.Accept(agent_state_in_->get(), m.robot_id,
                                     info.publication_handle)) {
        neighbour_drops_.DropForeign(wire::RobotRole("agent_state", static_cast<int>(m.robot_id)));
        return;
      }
      Offer(m.episode, state.value());
    });
  }
  return neighbours_.size() == awaited_.size();
}

void RobotLink::Offer(int episode, const cf::AgentState& state) {
  // States of earlier ticks are late leftovers of a timed-out tick: drop them.
  if (episode != episode_ || state.tick != tick_) return;
  for (std::size_t i = 0; i < awaited_.size(); ++i) {
    if (awaited_[i] == state.robot_id && !have_[i]) {
      have_[i] = true;
      neighbours_.push_back(state);
    }
  }
}

void RobotLink::Command(const cf::WorldSnapshot& snapshot) {
  command_ = agent_.Act(snapshot, neighbours_);
  ++commands_;
  if (learning_) learning_->Collect(snapshot.episode, /*episode_over=*/false);
}

void RobotLink::Resend() {
  if (sent_state_) agent_state_out_->Write(*sent_state_);
  ++resends_;
}

void RobotLink::EndEpisode(const cf::WorldSnapshot& final_snapshot) {
  if (final_snapshot.episode == ended_episode_) return;
  ended_episode_ = final_snapshot.episode;
  agent_.EndEpisode(final_snapshot);
  if (learning_) learning_->Collect(final_snapshot.episode, /*episode_over=*/true);
}

void RobotLink::Report() const {
  if (learning_) learning_->Report();
  spdlog::info("agent {}: done, {} commands ({} resends), {} missing neighbour states, {} "
               "neighbour states refused (malformed or foreign)",
               RobotId(), commands_, resends_, agent_.MissingNeighbours(),
               neighbour_drops_.Counts().Total());
}

}  // namespace swarm::robot_agent
