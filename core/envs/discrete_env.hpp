#pragma once
/// The closed set of episodic environments with a discrete action set that `bnl-bench mdp` runs
/// (STYLE.md principle 10: one variant, one file per environment, one dispatch). Registered under
/// their Gymnasium ids: CartPole-v1, Acrobot-v1, MountainCar-v0, LunarLander-v2; MiniGrid's
/// DoorKey under its ids MiniGrid-DoorKey-{5x5,6x6,8x8,16x16}-v0 and the short names
/// DoorKey-5x5, DoorKey-6x6, DoorKey-8x8, DoorKey-16x16.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <variant>

#include "core/envs/acrobot.hpp"
#include "core/envs/cartpole.hpp"
#include "core/envs/door_key.hpp"
#include "core/envs/env_step.hpp"
#include "core/envs/lunar_lander.hpp"
#include "core/envs/mountain_car.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::envs {

using DiscreteEnv = std::variant<CartPole, Acrobot, MountainCar, DoorKey, LunarLander>;

/// The environment registered as `name` (Gymnasium id, e.g. "CartPole-v1"); nullopt if unknown.
std::optional<DiscreteEnv> MakeDiscreteEnv(std::string_view name);
/// Registered names, comma separated (for messages).
std::string_view DiscreteEnvNames();

int ObsDim(const DiscreteEnv& env);
int NumActions(const DiscreteEnv& env);
/// Gymnasium's reward_threshold of the environment (the return that counts as solved). MiniGrid
/// registers none; DoorKey's is the project's 0.9 (the goal within 11% of max_steps).
double RewardThreshold(const DiscreteEnv& env);

Eigen::VectorXf Reset(DiscreteEnv& env, math::Rng& rng);
/// One step; action in [0, NumActions) (std::invalid_argument otherwise).
EnvStep Step(DiscreteEnv& env, int action);

/// The names of the state's fields as envs.md gives them, in StateVector order.
std::span<const std::string_view> StateFields(const DiscreteEnv& env);
/// The full state (StateFields(env).size() x 1).
Eigen::VectorXd StateVector(const DiscreteEnv& env);
/// A key of the env's discrete state where it has one (DoorKey: layout, door, key, carrying and
/// agent pose, everything but step_count; two states have the same key iff they are equal), for
/// counting the distinct states an episode visits. nullopt for the continuous-state envs.
std::optional<std::uint64_t> DiscreteStateKey(const DiscreteEnv& env);
/// Sets the full state and restarts the time limit (DoorKey: the limit counts from the state's
/// step_count); v must have StateFields(env).size() entries and be a valid state of the env
/// (std::invalid_argument otherwise).
void SetStateVector(DiscreteEnv& env, const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace swarm::core::envs
