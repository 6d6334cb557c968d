#pragma once
/// Pendulum-v1 exactly as Gymnasium computes it (../shared/specs/envs.md, "Pendulum-v1"): a rod
/// of mass 1 kg and length 1 m under g = 10 m/s^2 with a torque in [-2, 2] N m at the pivot;
/// semi-implicit Euler with dt = 0.05 s, speed clamped to |theta_dot| <= 8 rad/s, theta never
/// wrapped in the state, float64 state, float32 observation, no termination, 200-step limit.
///
/// The paper's sparse variants (§VII-C, "Sparse Pendulum" and "More Sparse Pendulum") are this
/// environment with another reward (PendulumConfig), not copies: 1 when the pendulum is within
/// 0.01 (or 0.001) rad of upright, else 0, with the same dynamics and the same time limit.
///
/// Reset draws theta ~ U[-pi, pi) and theta_dot ~ U[-1, 1) from the project's seeded Rng (not
/// numpy's PCG64).

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>

#include "core/envs/env_step.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::envs {

/// theta [rad, 0 = upright, any real number], theta_dot [rad/s, |theta_dot| <= 8 after a step].
struct PendulumState {
  double theta{0.0};
  double theta_dot{0.0};
};

/// Which reward a Pendulum gives.
struct PendulumConfig {
  /// Unset: Gymnasium's dense reward -(wrap(theta)^2 + 0.1 theta_dot^2 + 0.001 u^2). Set (> 0,
  /// [rad]): the sparse reward 1 when |wrap(theta)| <= upright_radius, else 0.
  std::optional<double> upright_radius;
};

/// Paper §VII-C: "Sparse Pendulum" (0.01 rad) and "More Sparse Pendulum" (0.001 rad).
inline constexpr double kSparsePendulumRadius = 0.01;
inline constexpr double kMoreSparsePendulumRadius = 0.001;

/// theta wrapped into [-pi, pi) as Gymnasium's cost does: ((x + pi) mod 2 pi) - pi with a floor
/// modulo (numpy's: fmod, then one period added when the signs differ).
double WrapPendulumAngle(double theta);

class Pendulum {
 public:
  static constexpr int kObsDim = 3;     ///< [cos theta, sin theta, theta_dot] as float32
  static constexpr int kActionDim = 1;  ///< the torque u [N m]
  static constexpr double kActionLow = -2.0;
  static constexpr double kActionHigh = 2.0;
  static constexpr int kMaxSteps = 200;  ///< v1 time limit
  static constexpr int kStateDim = 2;
  static constexpr std::array<std::string_view, kStateDim> kStateFields{"theta", "theta_dot"};

  /// The dense Gymnasium reward by default; upright_radius, if set, must be finite and > 0
  /// (std::invalid_argument otherwise).
  explicit Pendulum(const PendulumConfig& config = {});

  /// A new episode: theta ~ U[-pi, pi), theta_dot ~ U[-1, 1). Returns the observation.
  Eigen::VectorXf Reset(math::Rng& rng);

  /// One step with action (kActionDim x 1, finite; std::invalid_argument otherwise); any finite
  /// torque is clamped to [-2, 2] as u. The reward is computed from the state *before* the update
  /// and u. Then theta_dot' = clamp(theta_dot + (15 sin theta + 3 u) 0.05, -8, 8) and
  /// theta' = theta + 0.05 theta_dot'. Never terminates; truncated at 200 steps.
  EnvStep Step(const Eigen::Ref<const Eigen::VectorXd>& action);

  PendulumState State() const { return state_; }
  /// Sets the full state and the step count of the time limit (>= 0).
  void SetState(const PendulumState& state, int steps = 0);
  /// The state as kStateFields-ordered values (kStateDim x 1).
  Eigen::VectorXd StateVector() const;
  /// SetState from kStateFields-ordered values; v must have kStateDim entries.
  void SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps = 0);
  int Steps() const { return steps_; }
  Eigen::VectorXf Observation() const;

 private:
  double Reward(double u) const;

  PendulumConfig config_;
  PendulumState state_{};
  int steps_{0};
};

}  // namespace swarm::core::envs
