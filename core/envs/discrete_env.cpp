#include "core/envs/discrete_env.hpp"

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

}  // namespace

std::optional<DiscreteEnv> MakeDiscreteEnv(std::string_view name) {
  if (name == "CartPole-v1") return CartPole{};
  if (name == "Acrobot-v1") return Acrobot{};
  if (name == "MountainCar-v0") return MountainCar{};
  return std::nullopt;
}

std::string_view DiscreteEnvNames() { return "CartPole-v1, Acrobot-v1, MountainCar-v0"; }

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

void SetStateVector(DiscreteEnv& env, const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::visit([&](auto& e) { e.SetStateVector(v); }, env);
}

}  // namespace swarm::core::envs
