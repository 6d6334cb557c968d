#pragma once
/// Logic of one robot agent (no DDS): from world_state(k) and its graph in-neighbours'
/// agent_state(k) it computes the Eq. 13 consensus velocity, converts it to u = [v, dpsi], adds
/// the policy's correction (Eq. 14), clamps, and returns command(k).

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/config/scenario_config.hpp"
#include "core/formation/layout.hpp"
#include "core/formation/types.hpp"
#include "core/control/consensus.hpp"
#include "core/control/unicycle.hpp"
#include "core/math/rng.hpp"
#include "robot_agent/policy.hpp"

namespace swarm::robot_agent {

/// Stream id of agent randomness in DeriveSeed(seed, {kAgentStream, robot_id, episode}).
inline constexpr std::uint64_t kAgentStream = 0xA6E17;

/// The agent_state robot `robot_id` publishes at snapshot k: its p and v from the snapshot.
/// Throws std::invalid_argument if it is not a formation robot of the snapshot.
core::formation::AgentState AgentStateFromSnapshot(const core::formation::WorldSnapshot& snapshot,
                                                   int robot_id);

class RobotAgent {
 public:
  /// Throws std::invalid_argument if the scenario does not validate or robot_id is not a formation
  /// robot (0..n-1).
  RobotAgent(const core::config::ScenarioConfig& scenario, int robot_id, Policy policy,
             std::uint64_t seed);
  /// As above, with the scenario's layout built once and shared by every agent of a process
  /// (`layout` must be BuildLayout(scenario)): an agent process of 128 robots at 1024 robots
  /// would otherwise hold 128 copies of it, and read each robot's part of its own copy from
  /// cache-cold memory every tick (docs/benchmarks.md, "One command sample per agent process").
  RobotAgent(const core::config::ScenarioConfig& scenario,
             std::shared_ptr<const core::formation::ScenarioLayout> layout, int robot_id,
             Policy policy, std::uint64_t seed);

  int RobotId() const { return robot_id_; }
  /// Global ids of the robots whose agent_state this agent reads (N_i), ascending.
  const std::vector<int>& InNeighbours() const { return in_neighbour_ids_; }

  /// Reseeds the policy's random stream for episode `episode`; call at every tick-0 snapshot
  /// (Act does it by itself when it sees a new episode number).
  void ResetEpisode(int episode);

  /// command(k) from world_state(k) and the in-neighbours' agent_state(k), in any order. States of
  /// non-neighbours or for another tick are ignored; a missing neighbour is left out of Eq. 13 and
  /// counted (MissingNeighbours()). Throws std::invalid_argument if the snapshot lacks this robot.
  core::formation::Command Act(const core::formation::WorldSnapshot& snapshot,
                               std::span<const core::formation::AgentState> neighbours);
  /// As Act, but the correction is `decision`, chosen by the caller (the Python package's
  /// FormationEnv) instead of by the policy: the same consensus command, Eq. 14 combination and
  /// clamping. The policy is not consulted.
  core::formation::Command ActWithDecision(const core::formation::WorldSnapshot& snapshot,
                                           std::span<const core::formation::AgentState> neighbours,
                                           const PolicyDecision& decision);
  /// The consensus command u = [v, dpsi] (Eq. 13) this agent would correct at `snapshot`, from
  /// the in-neighbours' states (missing ones left out, not counted): what its observation
  /// (core/formation/observation.hpp) holds.
  core::control::UnicycleCommand ConsensusCommand(
      const core::formation::WorldSnapshot& snapshot,
      std::span<const core::formation::AgentState> neighbours);

  /// The final snapshot of an episode (end != kNone; no command is due): lets the policy close
  /// its last transition. The consensus command it sees is computed from the snapshot's own body
  /// states (what the neighbours would have sent).
  void EndEpisode(const core::formation::WorldSnapshot& final_snapshot);

  /// The learned policy, if this agent runs one (nullptr otherwise): install models, take
  /// experience, read its version.
  LearnedPolicy* Learned() { return std::get_if<LearnedPolicy>(&policy_); }
  const LearnedPolicy* Learned() const { return std::get_if<LearnedPolicy>(&policy_); }

  /// Neighbour states that were missing (or stale) over the agent's lifetime.
  std::uint64_t MissingNeighbours() const { return missing_neighbours_; }

 private:
  // Eq. 13 from the in-neighbours' states (missing ones left out and counted when count_missing),
  // and its unicycle command u.
  struct ConsensusOutput {
    Eigen::Vector2d v_des_mps;
    core::control::UnicycleCommand u;
  };
  ConsensusOutput Consensus(const core::formation::WorldSnapshot& snapshot,
                            std::span<const core::formation::AgentState> neighbours,
                            bool count_missing);
  // Act's body: `choose` (PolicyInput -> PolicyDecision) picks the correction.
  template <typename Choose>
  core::formation::Command Execute(const core::formation::WorldSnapshot& snapshot,
                                   std::span<const core::formation::AgentState> neighbours,
                                   Choose&& choose);

  core::config::ScenarioConfig scenario_;
  std::shared_ptr<const core::formation::ScenarioLayout> layout_;  // never null
  int robot_id_;
  std::vector<int> in_neighbour_ids_;
  Policy policy_;
  std::uint64_t seed_;
  int episode_{-1};
  core::math::Rng rng_;
  std::uint64_t missing_neighbours_{0};
  std::vector<core::control::NeighbourTerm> terms_;  ///< Eq. 13 terms, reused every tick
};

}  // namespace swarm::robot_agent
