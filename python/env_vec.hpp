#pragma once
/// N copies of any env of core/envs (docs/envs.md) stepped in one call, Gymnasium's vector-env
/// convention as python/cartpole_vec.hpp (which is CartPole-v1's faster special case): actions
/// (n,) integers for a discrete env, (n, action_dim) floats for a continuous one (or (n,) when
/// action_dim is 1); returns (obs float32 (n, obs_dim), rewards float64 (n,), terminated (n,),
/// truncated (n,), info). An ended episode restarts in the same step; its last observation is in
/// info["final_observation"] (rows where info["_final_observation"] is true).
///
/// Randomness: copy i resets from DeriveSeed(seed, {kVecResetStream, i}), as CartPoleVec's
/// copies do. No reward noise (make(name, reward_noise=True) has it for one env).

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/math/rng.hpp"
#include "python/gym_env.hpp"

namespace swarm::python {

namespace py = pybind11;

class EnvVec {
 public:
  /// n >= 1 copies of the env registered as `name`, reset with seed 0.
  EnvVec(const std::string& name, int n);

  py::tuple Reset(std::optional<std::uint64_t> seed);
  /// ValueError (std::invalid_argument) for actions of the wrong shape, type or range, before
  /// any copy moves.
  py::tuple Step(const py::handle& actions);
  /// (states float64 (n, state_dim) in state_fields order, steps int64 (n,)).
  py::tuple GetState() const;
  void SetState(const py::handle& states, const py::handle& steps);

  const std::string& Name() const { return name_; }
  int NumEnvs() const { return static_cast<int>(envs_.size()); }
  bool Discrete() const;
  int ObsDim() const;
  /// Discrete: the number of actions. Continuous: the action dimension.
  int ActionCount() const;

 private:
  Eigen::VectorXf ResetCopy(int i);
  std::string What() const;

  std::string name_;
  std::vector<CoreEnv> envs_;
  std::vector<core::math::Rng> rngs_;
};

}  // namespace swarm::python
