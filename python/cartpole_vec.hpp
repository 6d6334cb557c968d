#pragma once
/// N copies of CartPole-v1 stepped in one call (Gymnasium's vector-env convention), over
/// contiguous arrays, with the dynamics and resets of core/envs/cartpole.hpp (CartPoleDynamics,
/// CartPoleOutOfBounds, DrawCartPoleStart: one definition, shared with CartPole). An episode that ends (terminated or truncated) is reset
/// in the same step, as Gymnasium's SyncVectorEnv in its "same-step" autoreset mode: the returned
/// observation is the new episode's first, the last one is in info["final_observation"] (rows
/// where info["_final_observation"] is true).
///
/// Randomness: copy i resets from its own stream DeriveSeed(seed, {kVecResetStream, i}), so a
/// copy's episodes do not depend on N or on the other copies.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "core/envs/cartpole.hpp"
#include "core/math/rng.hpp"

namespace swarm::python {

namespace py = pybind11;

inline constexpr std::uint64_t kVecResetStream = 0x7EC;

class CartPoleVec {
 public:
  /// n >= 1 copies, reset with seed 0 (call reset(seed) to choose).
  explicit CartPoleVec(int n);

  /// (obs float32 (n, 4), info {}).
  py::tuple Reset(std::optional<std::uint64_t> seed);
  /// actions: n integers in {0, 1} (any integer dtype, shape (n,)); ValueError otherwise, before
  /// any copy moves. Returns (obs float32 (n, 4), rewards float64 (n,), terminated bool (n,),
  /// truncated bool (n,), info).
  py::tuple Step(const py::handle& actions);
  /// (states float64 (n, 4) in CartPole::kStateFields order, steps int64 (n,)).
  py::tuple GetState() const;
  void SetState(const py::handle& states, const py::handle& steps);
  int NumEnvs() const { return n_; }

 private:
  void ResetCopy(int i);
  void WriteObservation(int i, float* obs) const;

  int n_;
  std::vector<core::envs::CartPoleState> states_;
  std::vector<std::int64_t> steps_;
  std::vector<core::math::Rng> rngs_;
};



}  // namespace swarm::python
