#include "core/envs/door_key.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/envs/state_vector.hpp"

namespace swarm::core::envs {
namespace {

constexpr std::array<int, 4> kDirX{1, 0, -1, 0};
constexpr std::array<int, 4> kDirY{0, 1, 0, -1};

// An integer uniform in [low, high) (numpy's `integers` semantics), unbiased: engine outputs in
// the incomplete last block of `high - low` values are redrawn. Written out rather than
// std::uniform_int_distribution, whose algorithm the C++ standard leaves open, so layouts are
// the same with every standard library.
int DrawInteger(int low, int high, math::Rng& rng) {
  const std::uint64_t n = static_cast<std::uint64_t>(high - low);
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                              std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t u = rng();
  while (u >= limit) u = rng();
  return low + static_cast<int>(u % n);
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("DoorKey::SetState: " + what);
}

}  // namespace

DoorKey::DoorKey(int size) : size_(size) {
  if (size < 5) throw std::invalid_argument("DoorKey: size must be >= 5");
}

DoorKey::Cell DoorKey::CellAt(int x, int y) const {
  const int n = size_;
  const DoorKeyState& s = state_;
  if (x <= 0 || y <= 0 || x >= n - 1 || y >= n - 1) return Cell::kWall;
  if (x == s.wall_x) return y == s.door_y ? Cell::kDoor : Cell::kWall;
  if (x == n - 2 && y == n - 2) return Cell::kGoal;
  if (!s.carrying && x == s.key_x && y == s.key_y) return Cell::kKey;
  return Cell::kEmpty;
}

Eigen::VectorXf DoorKey::Reset(math::Rng& rng) {
  const int n = size_;
  DoorKeyState& s = state_;
  // MiniGrid's _gen_grid order: split column, agent (place_agent), door row, key (place_obj).
  s = DoorKeyState{};
  s.wall_x = DrawInteger(2, n - 2, rng);
  s.carrying = true;  // no key on the floor while the agent is placed
  s.key_x = -1;
  s.key_y = -1;
  s.door_y = -1;  // the column is all wall until the door is put in
  do {
    s.agent_x = DrawInteger(0, s.wall_x, rng);
    s.agent_y = DrawInteger(0, n, rng);
  } while (CellAt(s.agent_x, s.agent_y) != Cell::kEmpty);
  s.agent_dir = DrawInteger(0, 4, rng);
  s.door_y = DrawInteger(1, n - 2, rng);
  s.door = DoorState::kLocked;
  int kx = 0;
  int ky = 0;
  do {
    kx = DrawInteger(0, s.wall_x, rng);
    ky = DrawInteger(0, n, rng);
  } while (CellAt(kx, ky) != Cell::kEmpty || (kx == s.agent_x && ky == s.agent_y));
  s.carrying = false;
  s.key_x = kx;
  s.key_y = ky;
  s.step_count = 0;
  return Observation();
}

EnvStep DoorKey::Step(int action) {
  if (action < 0 || action >= kNumActions) {
    throw std::invalid_argument("DoorKey: action must be in [0, 7), got " +
                                std::to_string(action));
  }
  DoorKeyState& s = state_;
  ++s.step_count;
  const int fx = s.agent_x + kDirX[static_cast<std::size_t>(s.agent_dir)];
  const int fy = s.agent_y + kDirY[static_cast<std::size_t>(s.agent_dir)];
  const Cell front = CellAt(fx, fy);
  EnvStep out;
  switch (action) {
    case kTurnLeft:
      s.agent_dir = (s.agent_dir + 3) % 4;
      break;
    case kTurnRight:
      s.agent_dir = (s.agent_dir + 1) % 4;
      break;
    case kForward:
      if (front == Cell::kEmpty || front == Cell::kGoal ||
          (front == Cell::kDoor && s.door == DoorState::kOpen)) {
        s.agent_x = fx;
        s.agent_y = fy;
      }
      if (front == Cell::kGoal) {
        out.terminated = true;
        out.reward = 1.0 - 0.9 * (static_cast<double>(s.step_count) / MaxSteps());
      }
      break;
    case kPickup:
      if (front == Cell::kKey && !s.carrying) {
        s.carrying = true;
        s.key_x = -1;
        s.key_y = -1;
      }
      break;
    case kDrop:
      if (front == Cell::kEmpty && s.carrying) {
        s.carrying = false;
        s.key_x = fx;
        s.key_y = fy;
      }
      break;
    case kToggle:
      if (front == Cell::kDoor) {
        // The only key is yellow, like the door: carrying it is carrying the right key.
        if (s.door == DoorState::kLocked) {
          if (s.carrying) s.door = DoorState::kOpen;
        } else {
          s.door = s.door == DoorState::kOpen ? DoorState::kClosed : DoorState::kOpen;
        }
      }
      break;
    default:  // kDone
      break;
  }
  out.truncated = s.step_count >= MaxSteps();
  out.observation = Observation();
  return out;
}

void DoorKey::SetState(const DoorKeyState& state) {
  const int n = size_;
  Require(state.wall_x >= 2 && state.wall_x <= n - 3, "wall_x must be in [2, N-3]");
  Require(state.door_y >= 1 && state.door_y <= n - 2, "door_y must be in [1, N-2]");
  Require(state.door == DoorState::kOpen || state.door == DoorState::kClosed ||
              state.door == DoorState::kLocked,
          "door_state must be 0, 1 or 2");
  Require(state.agent_dir >= 0 && state.agent_dir <= 3, "agent_dir must be in [0, 3]");
  Require(state.step_count >= 0, "step_count must be >= 0");
  const DoorKeyState previous = state_;
  state_ = state;
  // Cells are checked against the new layout; the agent is not a cell object, so the key's cell
  // is checked against the agent's separately.
  const Cell at_agent = CellAt(state.agent_x, state.agent_y);
  const bool agent_ok = at_agent == Cell::kEmpty || at_agent == Cell::kGoal ||
                        (at_agent == Cell::kDoor && state.door == DoorState::kOpen) ||
                        at_agent == Cell::kKey;  // rejected below as the key's cell
  bool key_ok = false;
  if (state.carrying) {
    key_ok = state.key_x == -1 && state.key_y == -1;
  } else {
    state_.carrying = true;  // look at the cell under the key without the key
    key_ok = CellAt(state.key_x, state.key_y) == Cell::kEmpty &&
             !(state.key_x == state.agent_x && state.key_y == state.agent_y);
    state_.carrying = false;
  }
  if (!agent_ok || !key_ok) {
    state_ = previous;
    Require(agent_ok, "the agent must be on an empty cell, the goal or the open door");
    Require(key_ok, "the key must be carried (key at -1,-1) or on an empty cell off the agent");
  }
}

Eigen::VectorXd DoorKey::StateVector() const {
  const DoorKeyState& s = state_;
  Eigen::VectorXd v(kStateDim);
  v << s.wall_x, s.door_y, static_cast<int>(s.door), s.carrying ? 1 : 0, s.key_x, s.key_y,
      s.agent_x, s.agent_y, s.agent_dir, s.step_count;
  return v;
}

void DoorKey::SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  CheckStateSize(v, kStateDim, "DoorKey");
  std::array<int, kStateDim> k{};
  for (int i = 0; i < kStateDim; ++i) {
    const double x = v(i);
    if (!std::isfinite(x) || x != std::round(x) || std::abs(x) > 1e9) {
      throw std::invalid_argument("DoorKey: state field " + std::string(kStateFields[i]) +
                                  " must be an integer");
    }
    k[static_cast<std::size_t>(i)] = static_cast<int>(x);
  }
  Require(k[3] == 0 || k[3] == 1, "carrying must be 0 or 1");
  DoorKeyState s;
  s.wall_x = k[0];
  s.door_y = k[1];
  s.door = static_cast<DoorState>(k[2]);
  s.carrying = k[3] == 1;
  s.key_x = k[4];
  s.key_y = k[5];
  s.agent_x = k[6];
  s.agent_y = k[7];
  s.agent_dir = k[8];
  s.step_count = k[9];
  SetState(s);
}

Eigen::VectorXf DoorKey::Observation() const {
  const DoorKeyState& s = state_;
  const float span = static_cast<float>(size_ - 1);
  const auto rel = [&](int to, int from) { return static_cast<float>(to - from) / span; };
  Eigen::VectorXf obs = Eigen::VectorXf::Zero(kObsDim);
  obs(0) = static_cast<float>(s.agent_x) / span;
  obs(1) = static_cast<float>(s.agent_y) / span;
  obs(2 + s.agent_dir) = 1.0f;
  obs(6) = s.carrying ? 1.0f : 0.0f;
  obs(7) = s.door == DoorState::kOpen ? 1.0f : 0.0f;
  obs(8) = s.door == DoorState::kLocked ? 1.0f : 0.0f;
  if (!s.carrying) {
    obs(9) = rel(s.key_x, s.agent_x);
    obs(10) = rel(s.key_y, s.agent_y);
  }
  obs(11) = rel(s.wall_x, s.agent_x);
  obs(12) = rel(s.door_y, s.agent_y);
  obs(13) = rel(size_ - 2, s.agent_x);
  obs(14) = rel(size_ - 2, s.agent_y);
  return obs;
}

}  // namespace swarm::core::envs
