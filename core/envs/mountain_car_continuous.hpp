#pragma once
/// MountainCarContinuous-v0 exactly as Gymnasium computes it (../shared/specs/envs.md,
/// "MountainCarContinuous-v0"): MountainCar-v0's track, clamps and left wall, pushed by a
/// continuous force in [-1, 1] (power 0.0015), goal at p >= 0.45. The arithmetic of a step is
/// float64 and its result is **stored as float32** (so after hitting the wall the position is
/// float32(-1.2) = -1.2000000476837158); the observation is that float32 state. 999-step limit.
///
/// Reset draws the position uniformly in [-0.6, -0.4) from the project's seeded Rng (not numpy's
/// PCG64), velocity 0; like Gymnasium's, the reset state is float64 (not rounded).

#include <Eigen/Core>
#include <array>
#include <string_view>

#include "core/envs/env_step.hpp"
#include "core/envs/mountain_car.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::envs {

class MountainCarContinuous {
 public:
  static constexpr int kObsDim = 2;     ///< (position, velocity) as float32
  static constexpr int kActionDim = 1;  ///< the force
  static constexpr double kActionLow = -1.0;
  static constexpr double kActionHigh = 1.0;
  static constexpr int kMaxSteps = 999;  ///< v0 time limit
  static constexpr double kGoalPosition = 0.45;
  static constexpr int kStateDim = 2;
  static constexpr std::array<std::string_view, kStateDim> kStateFields{"position", "velocity"};

  /// A new episode: position ~ U[-0.6, -0.4), velocity 0. Returns the observation.
  Eigen::VectorXf Reset(math::Rng& rng);

  /// One step with action a (kActionDim x 1, finite; std::invalid_argument otherwise). Any
  /// finite a is accepted: force = clamp(a, -1, 1); v += force 0.0015 - 0.0025 cos(3 p), then
  /// MoveMountainCar; the new state is rounded to float32. Terminated when p >= 0.45 and v >= 0
  /// (tested on the float64 values, before the rounding). Reward -0.1 a^2 with the **unclipped**
  /// a, plus 100 on the terminating step.
  EnvStep Step(const Eigen::Ref<const Eigen::VectorXd>& action);

  MountainCarState State() const { return state_; }
  /// Sets the full state (used as given, float64) and the step count of the time limit (>= 0).
  void SetState(const MountainCarState& state, int steps = 0);
  /// The state as kStateFields-ordered values (kStateDim x 1).
  Eigen::VectorXd StateVector() const;
  /// SetState from kStateFields-ordered values; v must have kStateDim entries.
  void SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps = 0);
  int Steps() const { return steps_; }
  Eigen::VectorXf Observation() const;

 private:
  MountainCarState state_{};
  int steps_{0};
};

}  // namespace swarm::core::envs
