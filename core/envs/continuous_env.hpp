#pragma once
/// The closed set of episodic environments with a continuous (box) action (STYLE.md principle
/// 10: one variant, one file per environment, one dispatch), the analogue of DiscreteEnv.
/// Registered: MountainCarContinuous-v0 and Pendulum-v1 (Gymnasium ids), and the paper's sparse
/// Pendulum variants (§VII-C) SparsePendulum-v1 (reward 1 within 0.01 rad of upright) and
/// MoreSparsePendulum-v1 (0.001 rad), and HalfCheetah-v4 (MuJoCo; 6 actions, 17 observations).

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string_view>
#include <variant>

#include "core/envs/env_step.hpp"
#include "core/envs/half_cheetah.hpp"
#include "core/envs/mountain_car_continuous.hpp"
#include "core/envs/pendulum.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::envs {

using ContinuousEnv = std::variant<MountainCarContinuous, Pendulum, HalfCheetah>;

/// The environment registered as `name`; nullopt if unknown.
std::optional<ContinuousEnv> MakeContinuousEnv(std::string_view name);
/// Registered names, comma separated (for messages).
std::string_view ContinuousEnvNames();

int ObsDim(const ContinuousEnv& env);
int ActionDim(const ContinuousEnv& env);
/// The action box: every entry in [ActionLow, ActionHigh] (Gymnasium's Box bounds). Step accepts
/// actions outside it and treats them as the environment does (clamps the force or torque).
double ActionLow(const ContinuousEnv& env);
double ActionHigh(const ContinuousEnv& env);

Eigen::VectorXf Reset(ContinuousEnv& env, math::Rng& rng);
/// One step; action is ActionDim(env) x 1 and finite (std::invalid_argument otherwise).
EnvStep Step(ContinuousEnv& env, const Eigen::Ref<const Eigen::VectorXd>& action);

/// The names of the state's fields as envs.md gives them, in StateVector order.
std::span<const std::string_view> StateFields(const ContinuousEnv& env);
/// The full state (StateFields(env).size() x 1).
Eigen::VectorXd StateVector(const ContinuousEnv& env);
/// Sets the full state and restarts the time limit; v must have StateFields(env).size()
/// entries (std::invalid_argument otherwise).
void SetStateVector(ContinuousEnv& env, const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace swarm::core::envs
