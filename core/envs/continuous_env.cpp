#include "core/envs/continuous_env.hpp"

namespace swarm::core::envs {

std::optional<ContinuousEnv> MakeContinuousEnv(std::string_view name) {
  if (name == "MountainCarContinuous-v0") return MountainCarContinuous{};
  if (name == "Pendulum-v1") return Pendulum{};
  if (name == "SparsePendulum-v1") return Pendulum({kSparsePendulumRadius});
  if (name == "MoreSparsePendulum-v1") return Pendulum({kMoreSparsePendulumRadius});
  if (name == "HalfCheetah-v4") return HalfCheetah{};
  return std::nullopt;
}

std::string_view ContinuousEnvNames() {
  return "MountainCarContinuous-v0, Pendulum-v1, SparsePendulum-v1, MoreSparsePendulum-v1, "
         "HalfCheetah-v4";
}

int ObsDim(const ContinuousEnv& env) {
  return std::visit([](const auto& e) { return std::decay_t<decltype(e)>::kObsDim; }, env);
}

int ActionDim(const ContinuousEnv& env) {
  return std::visit([](const auto& e) { return std::decay_t<decltype(e)>::kActionDim; }, env);
}

double ActionLow(const ContinuousEnv& env) {
  return std::visit([](const auto& e) { return std::decay_t<decltype(e)>::kActionLow; }, env);
}

double ActionHigh(const ContinuousEnv& env) {
  return std::visit([](const auto& e) { return std::decay_t<decltype(e)>::kActionHigh; }, env);
}

Eigen::VectorXf Reset(ContinuousEnv& env, math::Rng& rng) {
  return std::visit([&](auto& e) { return e.Reset(rng); }, env);
}

EnvStep Step(ContinuousEnv& env, const Eigen::Ref<const Eigen::VectorXd>& action) {
  return std::visit([&](auto& e) { return e.Step(action); }, env);
}

std::span<const std::string_view> StateFields(const ContinuousEnv& env) {
  return std::visit(
      [](const auto& e) {
        return std::span<const std::string_view>(std::decay_t<decltype(e)>::kStateFields);
      },
      env);
}

Eigen::VectorXd StateVector(const ContinuousEnv& env) {
  return std::visit([](const auto& e) { return e.StateVector(); }, env);
}

void SetStateVector(ContinuousEnv& env, const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::visit([&](auto& e) { e.SetStateVector(v); }, env);
}

}  // namespace swarm::core::envs
