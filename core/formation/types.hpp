#pragma once
/// Messages of the formation task, shared by every process (and mirrored 1:1 by the DDS wire
/// types in idl/). Body ids: formation robots are 0..n-1 (formations in config order, robots in
/// list order), dynamic obstacles n..n+m-1 (paper VII-D: robots 0-3 in formation, 4-7 obstacles).

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

namespace swarm::core::formation {

enum class BodyKind : std::uint8_t {
  kRobot = 0,     ///< formation robot, driven by a robot agent
  kObstacle = 1,  ///< scripted dynamic obstacle
};

/// Why an episode ended (kNone while it runs).
enum class EpisodeEnd : std::uint8_t {
  kNone = 0,
  kSuccess = 1,    ///< every formation robot at its goal at the same tick
  kCollision = 2,  ///< a formation robot collided (with a robot, obstacle, wall or box)
  kTimeout = 3,    ///< max_steps ticks without success or collision
};

/// Observable state of one body at a tick (paper §VI-A s^o plus heading and kind).
struct BodyState {
  int id{0};
  BodyKind kind{BodyKind::kRobot};
  Eigen::Vector2d p_m{Eigen::Vector2d::Zero()};    ///< position, world frame [m]
  Eigen::Vector2d v_mps{Eigen::Vector2d::Zero()};  ///< velocity, world frame [m/s]
  double heading_rad{0.0};                         ///< in (-pi, pi]
  double radius_m{0.1};
};

/// Per formation robot outcome of the step that led to this tick.
struct RobotStatus {
  int id{0};
  double reward{0.0};    ///< Eq. 16 for the last step (0 at tick 0)
  bool done{false};      ///< arrived (sticky) or the episode has ended
  bool collided{false};  ///< in collision at this tick
  bool at_goal{false};   ///< ||p - p_g|| <= goal tolerance at this tick
  /// Its command for the step that led here was missing: the world held it safely
  /// (world_sim/world.hpp); neighbours and the orchestrator read this as "agent not answering".
  bool held{false};
};

/// The world's state at tick k (topic swarm/world_state). bodies[i].id == i, robots[i].id == i.
struct WorldSnapshot {
  std::uint64_t run_id{0};
  int episode{0};
  int tick{0};  ///< 0 after a reset; the simulated time is tick * dt
  std::vector<BodyState> bodies;
  std::vector<RobotStatus> robots;
  EpisodeEnd end{EpisodeEnd::kNone};  ///< != kNone: last snapshot of the episode, no commands
  std::uint32_t held_commands{0};     ///< commands missing so far in this episode (held instead)
  /// Smallest model version among the commands applied so far in this episode (0 before any;
  /// non-learning policies always send 0).
  std::uint32_t policy_version{0};
};

/// A robot agent's command for tick k (topic swarm/command): the executed u = [v, dpsi].
struct Command {
  int robot_id{0};
  int tick{0};
  double speed_mps{0.0};           ///< v in [0, v_max]
  double heading_change_rad{0.0};  ///< dpsi in [-max_turn, max_turn] for this step
  int action_index{-1};            ///< index in the discrete action set, -1 if none
  std::uint32_t policy_version{0};
  /// In-neighbour states that had not arrived when this command was computed (left out of
  /// Eq. 13); always 0 in process. The world sums them into metrics.json.
  std::uint32_t missing_neighbours{0};
  /// Epistemic uncertainty zeta of the chosen action: the square root of its epistemic
  /// variance (Eq. 7) at this observation, from the model's posterior. NaN when there was no
  /// learned decision (a non-learned policy, no model yet, an arrived robot, or a model without
  /// posteriors such as DQN, or a step the threat gate left to consensus). Recorded in decisions.csv (world_sim/run_recorder.hpp).
  double zeta{std::numeric_limits<double>::quiet_NaN()};
  /// The exploration record of the same decision (core/learning/exploration_log.hpp): whether the
  /// exploration rule left the greedy action (before the safety shield; 1 yes, 0 no, -1 no learned
  /// decision), and the chosen action's Eq. 12 intrinsic variance rho^2, posterior noise estimate
  /// b/(a-1) and IDS ratio Delta^p / I; NaN where the rule has none. Recorded in decisions.csv.
  int explored{-1};
  double rho2{std::numeric_limits<double>::quiet_NaN()};
  double noise_variance{std::numeric_limits<double>::quiet_NaN()};
  double ratio{std::numeric_limits<double>::quiet_NaN()};
  /// The epistemic gate of the same decision (robot_agent/learned_policy.hpp): 1 closed (the
  /// robot handed over to the gate's fallback), 0 open, -1 not judged (no gate, no learned
  /// decision, or no posterior). Recorded in decisions.csv.
  int epistemic_gate{-1};
};

/// What a robot publishes to its graph neighbours at tick k (topic swarm/agent_state): its p and
/// v from world snapshot k.
struct AgentState {
  int robot_id{0};
  int tick{0};
  Eigen::Vector2d p_m{Eigen::Vector2d::Zero()};
  Eigen::Vector2d v_mps{Eigen::Vector2d::Zero()};
};

}  // namespace swarm::core::formation
