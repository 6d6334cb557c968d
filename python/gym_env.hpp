#pragma once
/// One environment of core/envs (docs/envs.md) with Gymnasium's calling convention, for the
/// extension module: reset(seed) -> (obs, info), step(action) -> (obs, reward, terminated,
/// truncated, info), and the full state out and in (get_state / set_state). The Python wrapper
/// (python/bnl_swarm/envs.py) adds the spaces.
///
/// Randomness: reset(seed) reseeds the env's two streams, DeriveSeed(seed, {kResetStream}) for
/// the reset draws and DeriveSeed(seed, {kRewardNoiseStream}) for the reward noise; reset()
/// without a seed continues them (seed 0 before the first seeded reset), as Gymnasium's
/// np_random does.

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "core/envs/continuous_env.hpp"
#include "core/envs/discrete_env.hpp"
#include "core/math/rng.hpp"

namespace swarm::python {

namespace py = pybind11;

inline constexpr std::uint64_t kResetStream = 0x6E5E7;
inline constexpr std::uint64_t kRewardNoiseStream = 0x6015E;

/// Any env of core/envs, discrete or continuous.
using CoreEnv = std::variant<core::envs::DiscreteEnv, core::envs::ContinuousEnv>;
/// The env registered as `name`; std::invalid_argument listing the names otherwise.
CoreEnv MakeCoreEnv(const std::string& name);
/// Sets the full state (state_fields order) and the time limit's step count (DoorKey: its
/// step_count is part of the state, and `steps` must equal it or be omitted).
void SetCoreEnvState(CoreEnv& env, const Eigen::VectorXd& state, std::optional<int> steps);
/// Steps since the last reset.
int CoreEnvSteps(const CoreEnv& env);

class GymEnv {
 public:
  /// The env registered as `name` (DiscreteEnvNames / ContinuousEnvNames); std::invalid_argument
  /// listing the names otherwise. reward_noise: rewards r + eps, eps ~ N(0, noise_scale |r|)
  /// (paper §VII-B; core/envs/reward_noise.hpp), the noise-free reward in info["raw_reward"].
  GymEnv(const std::string& name, bool reward_noise, double noise_scale);

  py::tuple Reset(std::optional<std::uint64_t> seed);
  /// Discrete: an integer in [0, n). Continuous: an array-like of shape (action_dim,) (a scalar
  /// when action_dim is 1), finite. std::invalid_argument (ValueError) otherwise.
  py::tuple Step(const py::handle& action);

  /// (state: float64 array in state_fields order, steps since reset: int).
  py::tuple GetState() const;
  /// Sets the full state and the time limit's step count (DoorKey: its step_count is part of
  /// the state and `steps` must equal it or be omitted).
  void SetState(const py::handle& state, std::optional<int> steps);

  const std::string& Name() const { return name_; }
  bool Discrete() const { return std::holds_alternative<core::envs::DiscreteEnv>(env_); }
  int ObsDim() const;
  /// Discrete: the number of actions. Continuous: the action dimension.
  int ActionCount() const;
  double ActionLow() const;
  double ActionHigh() const;
  py::list StateFields() const;
  int Steps() const;
  bool RewardNoise() const { return reward_noise_; }

 private:
  py::tuple Finish(const core::envs::EnvStep& step);

  std::string name_;
  CoreEnv env_;
  bool reward_noise_;
  double noise_scale_;
  core::math::Rng reset_rng_;
  core::math::Rng noise_rng_;
};



}  // namespace swarm::python
