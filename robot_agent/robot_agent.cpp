#include "robot_agent/robot_agent.hpp"

#include <stdexcept>
#include <utility>

#include "core/control/consensus.hpp"
#include "core/control/unicycle.hpp"

namespace swarm::robot_agent {

namespace cf = core::formation;
namespace cc = core::control;

cf::AgentState AgentStateFromSnapshot(const cf::WorldSnapshot& snapshot, int robot_id) {
  if (robot_id < 0 || robot_id >= static_cast<int>(snapshot.bodies.size()) ||
      snapshot.bodies[robot_id].kind != cf::BodyKind::kRobot) {
    throw std::invalid_argument("AgentStateFromSnapshot: not a formation robot of the snapshot");
  }
  const cf::BodyState& b = snapshot.bodies[robot_id];
  return {robot_id, snapshot.tick, b.p_m, b.v_mps};
}

RobotAgent::RobotAgent(const core::config::ScenarioConfig& scenario, int robot_id, Policy policy,
                       std::uint64_t seed)
    : RobotAgent(scenario, std::make_shared<const cf::ScenarioLayout>(cf::BuildLayout(scenario)),
                 robot_id, std::move(policy), seed) {}

RobotAgent::RobotAgent(const core::config::ScenarioConfig& scenario,
                       std::shared_ptr<const cf::ScenarioLayout> layout, int robot_id,
                       Policy policy, std::uint64_t seed)
    : scenario_(scenario),
      layout_(std::move(layout)),
      robot_id_(robot_id),
      policy_(std::move(policy)),
      seed_(seed) {
  if (!layout_) throw std::invalid_argument("RobotAgent: no layout");
  if (robot_id < 0 || robot_id >= layout_->robot_count) {
    throw std::invalid_argument("RobotAgent: robot id " + std::to_string(robot_id) +
                                " is not a formation robot");
  }
  for (const cf::InNeighbour& n : layout_->robots[robot_id].in_neighbours) {
    in_neighbour_ids_.push_back(n.robot_id);
  }
  ResetEpisode(0);
}

void RobotAgent::ResetEpisode(int episode) {
  episode_ = episode;
  rng_ = core::math::MakeRng(seed_, {kAgentStream, static_cast<std::uint64_t>(robot_id_),
                                     static_cast<std::uint64_t>(episode)});
}

RobotAgent::ConsensusOutput RobotAgent::Consensus(const cf::WorldSnapshot& snapshot,
                                                 std::span<const cf::AgentState> neighbours,
                                                 bool count_missing) {
  const cf::BodyState& self = snapshot.bodies[robot_id_];
  const cf::RobotLayout& me = layout_->robots[robot_id_];
  // Eq. 13 terms in the layout's (ascending id) order, whatever order the states arrived in, so
  // the floating-point sum is the same in every transport.
  terms_.clear();
  for (const cf::InNeighbour& n : me.in_neighbours) {
    const cf::AgentState* found = nullptr;
    for (const cf::AgentState& s : neighbours) {
      if (s.robot_id == n.robot_id && s.tick == snapshot.tick) found = &s;
    }
    if (found == nullptr) {
      if (count_missing) ++missing_neighbours_;
      continue;
    }
    terms_.push_back({found->p_m, found->v_mps, n.d_m, n.a});
  }
  ConsensusOutput out;
  out.v_des_mps = cc::FormationVelocity(scenario_.consensus, self.p_m, me.goal_m, terms_);
  out.u = cc::CartesianToUnicycle(scenario_.unicycle, self.heading_rad, out.v_des_mps);
  return out;
}

cf::Command RobotAgent::Act(const cf::WorldSnapshot& snapshot,
                            std::span<const cf::AgentState> neighbours) {
  return Execute(snapshot, neighbours,
                 [&](const PolicyInput& input) { return Decide(policy_, input, rng_); });
}

cf::Command RobotAgent::ActWithDecision(const cf::WorldSnapshot& snapshot,
                                        std::span<const cf::AgentState> neighbours,
                                        const PolicyDecision& decision) {
  return Execute(snapshot, neighbours, [&](const PolicyInput&) { return decision; });
}

cc::UnicycleCommand RobotAgent::ConsensusCommand(const cf::WorldSnapshot& snapshot,
                                                 std::span<const cf::AgentState> neighbours) {
  if (static_cast<int>(snapshot.bodies.size()) != layout_->BodyCount()) {
    throw std::invalid_argument(
        "RobotAgent::ConsensusCommand: snapshot does not match the scenario");
  }
  return Consensus(snapshot, neighbours, /*count_missing=*/false).u;
}

template <typename Choose>
cf::Command RobotAgent::Execute(const cf::WorldSnapshot& snapshot,
                                std::span<const cf::AgentState> neighbours, Choose&& choose) {
  if (static_cast<int>(snapshot.bodies.size()) != layout_->BodyCount()) {
    throw std::invalid_argument("RobotAgent::Act: snapshot does not match the scenario");
  }
  // Tick 0 starts the episode's random stream afresh, also when a restarted world replays it.
  if (snapshot.episode != episode_ || snapshot.tick == 0) ResetEpisode(snapshot.episode);
  const std::uint64_t missing_before = missing_neighbours_;
  const ConsensusOutput c = Consensus(snapshot, neighbours, /*count_missing=*/true);
  const PolicyInput input{snapshot, *layout_, scenario_, robot_id_, c.v_des_mps, c.u};
  const PolicyDecision decision = choose(input);
  const cc::UnicycleCommand executed =
      cc::CombineCommands(scenario_.unicycle, c.u, decision.correction);  // Eq. 14

  cf::Command command;
  command.robot_id = robot_id_;
  command.tick = snapshot.tick;
  command.speed_mps = executed.v_mps;
  command.heading_change_rad = executed.dpsi_rad;
  command.action_index = decision.action_index;
  command.policy_version = decision.policy_version;
  command.zeta = decision.zeta;
  command.explored = decision.explored;
  command.rho2 = decision.rho2;
  command.noise_variance = decision.noise_variance;
  command.ratio = decision.ratio;
  command.epistemic_gate = decision.epistemic_gate;
  command.missing_neighbours = static_cast<std::uint32_t>(missing_neighbours_ - missing_before);
  return command;
}

void RobotAgent::EndEpisode(const cf::WorldSnapshot& final_snapshot) {
  if (static_cast<int>(final_snapshot.bodies.size()) != layout_->BodyCount()) {
    throw std::invalid_argument("RobotAgent::EndEpisode: snapshot does not match the scenario");
  }
  std::vector<cf::AgentState> states;
  for (int j : in_neighbour_ids_) states.push_back(AgentStateFromSnapshot(final_snapshot, j));
  const ConsensusOutput c = Consensus(final_snapshot, states, /*count_missing=*/false);
  const PolicyInput input{final_snapshot, *layout_, scenario_, robot_id_, c.v_des_mps, c.u};
  robot_agent::EndEpisode(policy_, input);
}

}  // namespace swarm::robot_agent
