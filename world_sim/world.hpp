#pragma once
/// The authoritative world: owns every body, integrates the formation robots' unicycles (Eq. 15)
/// and the scripted obstacles, detects collisions and near misses with FCL, computes the Eq. 16
/// rewards and ends episodes (collision, every robot at its goal, or max_steps).
///
/// Tick protocol (DESIGN.md §3): Snapshot() is world_state(k); Step() takes the commands received
/// for tick k and produces world_state(k+1). A robot whose command is missing (or is for another
/// tick) holds its last command, and the fault is counted.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/config/scenario_config.hpp"
#include "core/formation/layout.hpp"
#include "core/formation/scenario.hpp"
#include "core/formation/types.hpp"

namespace swarm::world_sim {

class CollisionWorld;  // FCL state (world_sim/collision_world.hpp)

/// Safe hold: a robot whose command for a step is missing keeps its heading (no turn) and brakes,
/// its speed multiplied by this factor each step (0.5: from v_max = 0.5 m/s under 1 cm/s in six
/// steps), so a robot whose agent died or hangs comes to rest on a straight line instead of
/// replaying its last turn in a circle. Within the unicycle limits (speed in [0, v_max], turn 0).
inline constexpr double kSafeHoldSpeedFactor = 0.5;

/// What one Step() did.
struct StepReport {
  int held_commands{0};             ///< robots in safe hold in this step (command missing)
  std::vector<int> held_robot_ids;  ///< which ones, ascending
  int collided_robots{0};           ///< formation robots in collision after the step
  int near_misses{0};               ///< robot-body pairs with 0 <= clearance < near_miss_margin_m
};

class World {
 public:
  /// Validates the scenario (std::invalid_argument listing the problems) and resets episode 0.
  World(const core::config::ScenarioConfig& scenario, std::uint64_t seed, std::uint64_t run_id = 0);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Starts episode `episode` (>= 0) from GenerateEpisode(scenario, seed, episode): tick 0, all
  /// robots at rest with their last command [0, 0], held counter 0.
  void ResetEpisode(int episode);

  /// world_state(k).
  const core::formation::WorldSnapshot& Snapshot() const { return snapshot_; }

  /// Advances from tick k to k+1 with the commands received for tick k, any order, at most one
  /// per robot (std::invalid_argument for an unknown robot id or a duplicate). Commands whose
  /// tick is not k count as missing: that robot is in safe hold for the step (kSafeHoldSpeedFactor)
  /// and flagged `held` in the next snapshot. Speeds and heading changes are clamped to the
  /// unicycle limits. Throws std::logic_error if the episode has already ended.
  StepReport Step(std::span<const core::formation::Command> commands);

  /// True once the current episode has ended (Snapshot().end != kNone).
  bool EpisodeDone() const { return snapshot_.end != core::formation::EpisodeEnd::kNone; }

  /// Commands held (missing) in the current episode, and over the world's lifetime.
  std::uint32_t HeldCommandsEpisode() const { return snapshot_.held_commands; }
  std::uint64_t HeldCommandsTotal() const { return held_total_; }
  /// Near misses counted in the current episode.
  std::uint64_t NearMissesEpisode() const { return near_misses_episode_; }

  const core::formation::ScenarioLayout& Layout() const { return layout_; }
  const core::config::ScenarioConfig& Scenario() const { return scenario_; }

 private:
  void UpdateStatus(bool first_tick);

  core::config::ScenarioConfig scenario_;
  core::formation::ScenarioLayout layout_;
  std::uint64_t seed_;
  core::formation::EpisodeScenario plan_;
  core::formation::WorldSnapshot snapshot_;
  std::vector<core::formation::Command> last_commands_;  ///< by robot id
  std::vector<bool> arrived_;                            ///< sticky, by robot id
  std::vector<double> obstacle_headings_;                ///< of the episode's paths [rad]
  // Per-step scratch, kept so that a step allocates nothing: commands seen and fresh (by robot
  // id), every body's position for the collision world.
  std::vector<bool> seen_;
  std::vector<bool> fresh_;
  std::vector<Eigen::Vector2d> positions_;
  bool commanded_{false};  ///< a fresh command has been applied in this episode
  std::unique_ptr<CollisionWorld> collision_;
  std::uint64_t held_total_{0};
  std::uint64_t near_misses_episode_{0};
  int last_near_misses_{0};
};

}  // namespace swarm::world_sim
