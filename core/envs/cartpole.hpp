#pragma once
/// CartPole-v1 exactly as Gymnasium computes it (../shared/specs/envs.md, "CartPole-v1"): the
/// same constants, explicit Euler integrator, order of operations, float64 state, float32
/// observation, strict termination thresholds and the 500-step time limit. A state set with
/// SetState steps bit for bit as Gymnasium does (with glibc's sin/cos, envs.md "Bit-exactness").
///
/// Reset draws the four state entries uniformly in [-0.05, 0.05) from the project's seeded Rng,
/// not numpy's PCG64, so reset states differ from Gymnasium's for the same seed; SetState gives
/// any recorded state.

#include <array>
#include <string_view>

#include "core/envs/env_step.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::envs {

/// (x [m], x_dot [m/s], theta [rad, 0 = upright, > 0 leans to +x], theta_dot [rad/s]).
struct CartPoleState {
  double x{0.0};
  double x_dot{0.0};
  double theta{0.0};
  double theta_dot{0.0};
};

/// One explicit Euler step of tau = 0.02 s from s under push `action` (1: +10 N, any other value:
/// -10 N; callers check the range): the one definition of CartPole's dynamics, shared by
/// CartPole::Step and the batched stepping of the Python package (python/vector_env.cpp).
CartPoleState CartPoleDynamics(const CartPoleState& s, int action);
/// The start of an episode: every entry ~ U[-0.05, 0.05), drawn from rng in field order (the one
/// definition of the reset distribution, shared as CartPoleDynamics is).
CartPoleState DrawCartPoleStart(math::Rng& rng);
/// True when s is past a termination threshold (|x| > 2.4 m or |theta| > 12 degrees).
bool CartPoleOutOfBounds(const CartPoleState& s);

class CartPole {
 public:
  static constexpr int kObsDim = 4;
  static constexpr int kNumActions = 2;  ///< 0 pushes with -10 N, 1 with +10 N
  static constexpr int kMaxSteps = 500;  ///< v1 time limit
  static constexpr int kStateDim = 4;
  /// The state's field names, in the order of StateVector (as in envs.md).
  static constexpr std::array<std::string_view, kStateDim> kStateFields{"x", "x_dot", "theta",
                                                                        "theta_dot"};

  /// A new episode from rng: every state entry ~ U[-0.05, 0.05). Returns the observation.
  Eigen::VectorXf Reset(math::Rng& rng);

  /// One step of tau = 0.02 s. action must be 0 or 1 (std::invalid_argument otherwise). Reward
  /// 1.0 on every step, the terminating one included (0 once the episode has terminated).
  EnvStep Step(int action);

  CartPoleState State() const { return state_; }
  /// Sets the full state and the step count of the time limit (0 <= steps).
  void SetState(const CartPoleState& state, int steps = 0);
  /// The state as kStateFields-ordered values (kStateDim x 1).
  Eigen::VectorXd StateVector() const;
  /// SetState from kStateFields-ordered values; v must have kStateDim entries.
  void SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps = 0);
  int Steps() const { return steps_; }
  /// The state as float32 (Gymnasium's observation).
  Eigen::VectorXf Observation() const;

 private:
  CartPoleState state_{};
  int steps_{0};
  bool terminated_{false};
};

}  // namespace swarm::core::envs
