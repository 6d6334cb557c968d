#pragma once
/// The formation task (paper §VI-VII-D) as a multi-agent environment with PettingZoo's Parallel
/// API shape, for the extension module. It is the in-process runner's loop
/// (orchestrator/inproc_runner.cpp) opened up one tick at a time: the same world_sim::World
/// (bodies, Eq. 15 kinematics, FCL collisions, Eq. 16 rewards, episode ends), the same
/// robot_agent::RobotAgent per robot (Eq. 13 consensus, Eq. 14 combination and clamping), robots
/// handled in ascending id order, and the same world_sim::RunRecorder (trajectories.csv,
/// episodes.csv, the run metrics). So the same seed and the same corrections give the same bytes
/// as `swarm run --transport inproc`.
///
/// Agents are named "robot_0" .. "robot_{n-1}". An action is, per robot: an integer, the index
/// of a correction [dv, dpsi] in the scenario's action set (learning.speed_deltas_mps x
/// learning.heading_deltas_rad); an array-like [dv [m/s], dpsi [rad]], a raw correction; or None,
/// the run's own policy decides (the checkpoint's frozen learned policy when one is given, as in
/// `swarm eval`; else run.policy when it is not a learned one; else consensus, no correction).
///
/// Observation of each robot: core/formation/observation.hpp (float32,
/// ObservationSize(learning observation config) values), built as the learned policy builds it.
/// reward: the robot's Eq. 16 reward of the step; terminated: the episode ended in success or
/// collision; truncated: it reached scenario.max_steps.

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/formation/action_set.hpp"
#include "core/formation/observation.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "robot_agent/robot_agent.hpp"
#include "world_sim/run_recorder.hpp"
#include "world_sim/world.hpp"

namespace swarm::python {

namespace py = pybind11;

class FormationEnv {
 public:
  /// config_path: a run config YAML (configs/scenarios/*.yaml, configs/experiments/*.yaml).
  /// checkpoint: a policy checkpoint (or a run folder holding checkpoints/policy.ckpt) whose
  /// frozen policy answers None actions, adopted as `swarm eval` adopts it. record_dir: a folder
  /// that receives trajectories.csv, episodes.csv (and decisions.csv with a checkpoint) written
  /// by the runner's writer. Throws ValueError-mapped errors naming the file and the problem.
  FormationEnv(const std::string& config_path, const std::optional<std::string>& checkpoint,
               const std::optional<std::string>& record_dir);

  /// seed given: a new world and new agents from that seed, episode `episode` (default 0);
  /// none: the next episode (episode + 1) of the current seed (run.seed at first). Returns
  /// (observations, infos), dicts keyed by agent name.
  py::tuple Reset(std::optional<std::uint64_t> seed, std::optional<int> episode);
  /// actions: a dict {agent: action} with an entry for every agent, or None (all robots: the
  /// run's policy). Returns (observations, rewards, terminations, truncations, infos).
  py::tuple Step(const py::handle& actions);

  py::list Agents() const;
  py::list PossibleAgents() const;
  int NumRobots() const { return static_cast<int>(names_.size()); }
  int ObservationSize() const;
  int NumActions() const { return actions_.Size(); }
  /// The action set's corrections, (NumActions, 2): row a is [dv, dpsi] of action a.
  py::object Corrections() const;
  /// Snapshot of the current tick: bodies as (m, 6) float64 rows [x, y, vx, vy, heading, radius]
  /// plus episode, tick and end.
  py::dict State() const;
  /// The run metrics of the episodes closed so far (metrics.json's fields) and the last one.
  py::dict Metrics() const;
  py::dict LastEpisode() const;
  const core::config::RunConfig& Config() const { return config_; }
  std::string PolicyName() const;
  std::uint64_t Seed() const { return seed_; }

 private:
  void Build(std::uint64_t seed);
  robot_agent::PolicyDecision DecisionFrom(int robot, const py::handle& action) const;
  py::dict Observations();
  const core::formation::WorldSnapshot& Snapshot() const { return world_->Snapshot(); }
  void Inbox(int robot);

  core::config::RunConfig config_;
  std::vector<core::learning::QPolicySnapshot> frozen_models_;
  core::config::PolicyKind policy_kind_;
  core::formation::ActionSet actions_;
  core::formation::ObservationConfig observation_;
  std::optional<world_sim::RecorderFiles> files_;
  std::vector<std::string> names_;
  std::uint64_t seed_{0};
  int episode_{-1};
  std::optional<world_sim::World> world_;
  std::vector<robot_agent::RobotAgent> agents_;
  std::optional<world_sim::RunRecorder> recorder_;
  std::vector<core::formation::AgentState> states_;
  std::vector<core::formation::AgentState> inbox_;
  std::vector<core::formation::Command> commands_;
  Eigen::VectorXf obs_;
};



}  // namespace swarm::python
