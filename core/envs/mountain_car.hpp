#pragma once
/// MountainCar-v0 exactly as Gymnasium computes it (../shared/specs/envs.md, "MountainCar-v0"):
/// a car on the track y = 0.45 sin(3 p) + 0.55 between p = -1.2 and 0.6, too weak to drive up the
/// right hill directly. One step is one time unit (no dt). Velocity clamped to |v| <= 0.07,
/// position to [-1.2, 0.6], an inelastic wall on the left only; float64 state, float32
/// observation, 200-step time limit.
///
/// Reset draws the position uniformly in [-0.6, -0.4) from the project's seeded Rng (not numpy's
/// PCG64), velocity 0.

#include <array>
#include <string_view>

#include "core/envs/env_step.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::envs {

/// position in [-1.2, 0.6] and velocity in [-0.07, 0.07] (track units, per step).
struct MountainCarState {
  double position{0.0};
  double velocity{0.0};
};

/// The track, clamps and wall shared by MountainCar-v0 and MountainCarContinuous-v0.
inline constexpr double kMountainCarMinPosition = -1.2;
inline constexpr double kMountainCarMaxPosition = 0.6;
inline constexpr double kMountainCarMaxSpeed = 0.07;
inline constexpr double kMountainCarGravity = 0.0025;

/// The shared tail of both cars' updates, given the velocity after the push: clamp it to
/// +-0.07, move, clamp the position to [-1.2, 0.6], and stop at the left wall (p == -1.2 and
/// v < 0 -> v = 0; none on the right).
MountainCarState MoveMountainCar(double position, double velocity);

class MountainCar {
 public:
  static constexpr int kObsDim = 2;      ///< (position, velocity) as float32
  static constexpr int kNumActions = 3;  ///< 0 accelerate left, 1 none, 2 accelerate right
  static constexpr int kMaxSteps = 200;  ///< v0 time limit
  static constexpr double kGoalPosition = 0.5;
  static constexpr int kStateDim = 2;
  static constexpr std::array<std::string_view, kStateDim> kStateFields{"position", "velocity"};

  /// A new episode: position ~ U[-0.6, -0.4), velocity 0. Returns the observation.
  Eigen::VectorXf Reset(math::Rng& rng);

  /// v += (a - 1) 0.001 + cos(3 p) (-0.0025), then MoveMountainCar. action in {0, 1, 2}
  /// (std::invalid_argument otherwise). Terminated when p >= 0.5 and v >= 0 after the update;
  /// reward -1.0 on every step, the terminating one included.
  EnvStep Step(int action);

  MountainCarState State() const { return state_; }
  /// Sets the full state and the step count of the time limit (>= 0).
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
