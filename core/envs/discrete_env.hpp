#pragma once
/// The closed set of episodic environments with a discrete action set that `bnl-bench mdp` runs
/// (STYLE.md principle 10: one variant, one file per environment, one dispatch). Registered under
/// their Gymnasium ids: CartPole-v1, Acrobot-v1, MountainCar-v0.

#include <optional>
#include <span>
#include <string_view>
#include <variant>

#include "core/envs/acrobot.hpp"
#include "core/envs/cartpole.hpp"
#include "core/envs/env_step.hpp"
#include "core/envs/mountain_car.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::envs {

using DiscreteEnv = std::variant<CartPole, Acrobot, MountainCar>;

/// The environment registered as `name` (Gymnasium id, e.g. "CartPole-v1"); nullopt if unknown.
std::optional<DiscreteEnv> MakeDiscreteEnv(std::string_view name);
/// Registered names, comma separated (for messages).
std::string_view DiscreteEnvNames();

int ObsDim(const DiscreteEnv& env);
int NumActions(const DiscreteEnv& env);
/// Gymnasium's reward_threshold of the environment (the return that counts as solved).
double RewardThreshold(const DiscreteEnv& env);

Eigen::VectorXf Reset(DiscreteEnv& env, math::Rng& rng);
/// One step; action in [0, NumActions) (std::invalid_argument otherwise).
EnvStep Step(DiscreteEnv& env, int action);

/// The names of the state's fields as envs.md gives them, in StateVector order.
std::span<const std::string_view> StateFields(const DiscreteEnv& env);
/// The full state (StateFields(env).size() x 1).
Eigen::VectorXd StateVector(const DiscreteEnv& env);
/// Sets the full state and restarts the time limit; v must have StateFields(env).size()
/// entries (std::invalid_argument otherwise).
void SetStateVector(DiscreteEnv& env, const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace swarm::core::envs
