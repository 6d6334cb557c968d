#pragma once
/// MiniGrid DoorKey (MiniGrid-DoorKey-NxN-v0, MiniGrid v3.1.0; ../shared/specs/envs.md, "MiniGrid
/// DoorKey"): an N x N grid walled at the border, split by a full-height wall at column
/// `wall_x` with one locked yellow door at (wall_x, door_y); a yellow key in the left room, the
/// goal at (N-2, N-2) in the right one. The agent must pick up the key, open the door and reach
/// the goal. Reward 1 - 0.9 step_count / max_steps on the step that enters the goal (terminated),
/// else 0; truncated once step_count >= max_steps = 10 N^2. Steps after the end are allowed and
/// behave as MiniGrid does (nothing stops them).
///
/// Coordinates as MiniGrid: x to the right, y down, (0, 0) top left. Directions 0 = +x (right),
/// 1 = +y (down), 2 = -x (left), 3 = -y (up).
///
/// Reset generates the layout in MiniGrid's order of draws (wall column, agent cell and
/// direction, door row, key cell; see Reset) with the same distributions, from the project's
/// seeded Rng instead of numpy's PCG64: layouts are MiniGrid's set of layouts with MiniGrid's
/// probabilities, but the layout of a given seed is not MiniGrid's. SetState loads any recorded
/// MiniGrid layout, agent pose and step count, and from there every step is MiniGrid's exactly.
///
/// The observation is a compact float32 vector for an MLP (kObsDim, see Observation), not
/// MiniGrid's 7x7x3 egocentric image: the whole state is in it, so the task is fully observed.

#include <array>
#include <string_view>

#include "core/envs/env_step.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::envs {

/// MiniGrid's door state encoding (the third image channel of a door).
enum class DoorState { kOpen = 0, kClosed = 1, kLocked = 2 };

/// The full state of a DoorKey episode: layout, key, agent pose and step count (cells in grid
/// coordinates). The border, the goal at (N-2, N-2) and the wall column are implied by N and
/// wall_x.
struct DoorKeyState {
  int wall_x{2};  ///< the splitting wall's column, 2 <= wall_x <= N-3
  int door_y{1};  ///< the door's row in that column, 1 <= door_y <= N-2
  DoorState door{DoorState::kLocked};
  bool carrying{false};  ///< the agent holds the key (then key_x = key_y = -1)
  int key_x{1};          ///< the key's cell when it lies on the floor
  int key_y{1};
  int agent_x{1};
  int agent_y{2};
  int agent_dir{0};  ///< 0 right, 1 down, 2 left, 3 up
  int step_count{0};  ///< steps since the episode began (MiniGrid's step_count)

  bool operator==(const DoorKeyState&) const = default;
};

/// MiniGrid's actions (Discrete(7)).
enum DoorKeyAction : int {
  kTurnLeft = 0,
  kTurnRight = 1,
  kForward = 2,
  kPickup = 3,
  kDrop = 4,
  kToggle = 5,
  kDone = 6
};

class DoorKey {
 public:
  /// [agent_x/(N-1), agent_y/(N-1), direction one-hot (4), carrying, door open, door locked,
  /// (key - agent)/(N-1) (2; 0, 0 while carried), (door - agent)/(N-1) (2),
  /// (goal - agent)/(N-1) (2)].
  static constexpr int kObsDim = 15;
  static constexpr int kNumActions = 7;
  static constexpr int kStateDim = 10;
  /// DoorKeyState's fields in StateVector order (door_state: 0 open, 1 closed, 2 locked;
  /// carrying 0/1).
  static constexpr std::array<std::string_view, kStateDim> kStateFields{
      "wall_x", "door_y",  "door_state", "carrying",  "key_x",
      "key_y",  "agent_x", "agent_y",    "agent_dir", "step_count"};

  /// An N x N DoorKey (MiniGrid registers 5, 6, 8, 16); size >= 5 (std::invalid_argument
  /// otherwise).
  explicit DoorKey(int size = 5);

  int Size() const { return size_; }
  /// 10 N^2 (250, 360, 640, 2560 for the registered sizes).
  int MaxSteps() const { return 10 * size_ * size_; }

  /// A new layout, MiniGrid's generator with the project's Rng (integers in [low, high) drawn
  /// uniformly, without bias): wall_x in [2, N-3]; the agent on a uniformly drawn empty cell of
  /// the left room (x in [0, wall_x), y in [0, N), redrawn until empty) with direction in [0, 3];
  /// door_y in [1, N-3], locked; the key like the agent, also redrawn on the agent's cell.
  /// step_count 0. Returns the observation.
  Eigen::VectorXf Reset(math::Rng& rng);

  /// One step (step_count += 1 first). action in [0, 7) (std::invalid_argument otherwise):
  /// turn left/right; forward into an empty cell, the open door or the goal (terminated, reward
  /// 1 - 0.9 step_count / max_steps); pick up the key in front if nothing is carried; drop the key
  /// on an empty cell in front; toggle the door in front (locked: opens only while carrying the
  /// key, which is kept; open <-> closed otherwise); done does nothing. Walls, a closed door and
  /// the key block moves. truncated = step_count >= MaxSteps().
  EnvStep Step(int action);

  DoorKeyState State() const { return state_; }
  /// Loads a state. It must be a DoorKey state of this size (std::invalid_argument naming the
  /// problem otherwise): wall_x and door_y in range; agent_dir in [0, 3]; step_count >= 0; the
  /// agent inside the border, not in the wall and in the door's cell only when it is open; the
  /// key either carried (key at -1, -1) or on an empty cell (not wall, door, goal or the agent's
  /// cell). The time limit counts from state.step_count.
  void SetState(const DoorKeyState& state);
  /// The state as kStateFields-ordered values (kStateDim x 1).
  Eigen::VectorXd StateVector() const;
  /// SetState from kStateFields-ordered values; v must have kStateDim entries, each an integer
  /// (std::invalid_argument otherwise). The time limit counts from v's step_count.
  void SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v);
  int Steps() const { return state_.step_count; }
  Eigen::VectorXf Observation() const;

  /// What occupies a cell (the rendering-free content of MiniGrid's grid; the agent is not a
  /// cell object). Cells outside the grid count as walls.
  enum class Cell { kEmpty, kWall, kDoor, kKey, kGoal };
  Cell CellAt(int x, int y) const;

 private:
  int size_;
  DoorKeyState state_{};
};

}  // namespace swarm::core::envs
