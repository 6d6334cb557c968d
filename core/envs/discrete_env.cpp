#include "core/envs/discrete_env.hpp"

#include <array>
#include <string>

namespace swarm::core::envs {
namespace {

// Gymnasium's reward_threshold of each registered id.
template <typename Env>
constexpr double kThreshold = 0.0;
template <>
constexpr double kThreshold<CartPole> = 475.0;
template <>
constexpr double kThreshold<Acrobot> = -100.0;
template <>
constexpr double kThreshold<MountainCar> = -110.0;
template <>
constexpr double kThreshold<DoorKey> = 0.9;
template <>
constexpr double kThreshold<LunarLander> = 200.0;

// DoorKey sizes MiniGrid registers.
constexpr std::array<int, 4> kDoorKeySizes{5, 6, 8, 16};

}  // namespace

std::optional<DiscreteEnv> MakeDiscreteEnv(std::string_view name) {
  if (name == "CartPole-v1") return CartPole{};
  if (name == "Acrobot-v1") return Acrobot{};
  if (name == "MountainCar-v0") return MountainCar{};
  if (name == "LunarLander-v2") return LunarLander{};
  for (int n : kDoorKeySizes) {
    const std::string grid = std::to_string(n) + "x" + std::to_string(n);
    if (name == "DoorKey-" + grid || name == "MiniGrid-DoorKey-" + grid + "-v0") {
      return DoorKey(n);
    }
  }
  return std::nullopt;
}

std::string_view DiscreteEnvNames() {
  return "CartPole-v1, Acrobot-v1, MountainCar-v0, LunarLander-v2, DoorKey-5x5, DoorKey-6x6, "
         "DoorKey-8x8, DoorKey-16x16 (also as MiniGrid-DoorKey-NxN-v0)";
}

int ObsDim(const DiscreteEnv& env) {
  return std::visit([](const auto& e) { return std::decay_t<decltype(e)>::kObsDim; }, env);
}

int NumActions(const DiscreteEnv& env) {
  return std::visit([](const auto& e) { return std::decay_t<decltype(e)>::kNumActions; }, env);
}

double RewardThreshold(const DiscreteEnv& env) {
  return std::visit([](const auto& e) { return kThreshold<std::decay_t<decltype(e)>>; }, env);
}

Eigen::VectorXf Reset(DiscreteEnv& env, math::Rng& rng) {
  return std::visit([&](auto& e) { return e.Reset(rng); }, env);
}

EnvStep Step(DiscreteEnv& env, int action) {
  return std::visit([&](auto& e) { return e.Step(action); }, env);
}

std::span<const std::string_view> StateFields(const DiscreteEnv& env) {
  return std::visit(
      [](const auto& e) {
        return std::span<const std::string_view>(std::decay_t<decltype(e)>::kStateFields);
      },
      env);
}

Eigen::VectorXd StateVector(const DiscreteEnv& env) {
  return std::visit([](const auto& e) { return e.StateVector(); }, env);
}

std::optional<std::uint64_t> DiscreteStateKey(const DiscreteEnv& env) {
  const auto* door_key = std::get_if<DoorKey>(&env);
  if (door_key == nullptr) return std::nullopt;
  // Every field but step_count is a small non-negative integer or -1 (the key's cell while
  // carried): 5 bits each (grids up to 16 x 16, plus 1) pack the 9 fields into 45 bits. Read from
  // the struct, not StateVector(): this runs at every training step and allocates nothing.
  const DoorKeyState s = door_key->State();
  std::uint64_t key = 0;
  for (int field : {s.wall_x, s.door_y, static_cast<int>(s.door), s.carrying ? 1 : 0, s.key_x,
                    s.key_y, s.agent_x, s.agent_y, s.agent_dir}) {
    key = (key << 5) | static_cast<std::uint64_t>(field + 1);
  }
  return key;
}

void SetStateVector(DiscreteEnv& env, const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::visit([&](auto& e) { e.SetStateVector(v); }, env);
}

}  // namespace swarm::core::envs
