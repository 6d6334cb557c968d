#pragma once
/// Acrobot-v1 exactly as Gymnasium computes it (../shared/specs/envs.md, "Acrobot-v1"): two links
/// of length 1 m and mass 1 kg hanging from a fixed pivot, torque at the middle joint only; the
/// "book" (Sutton & Barto) equations, one classical RK4 step of dt = 0.2 s per env step, angles
/// wrapped into [-pi, pi], speeds clamped to |dtheta1| <= 4 pi and |dtheta2| <= 9 pi, torque noise
/// 0, float32 observation, 500-step time limit. A state set with SetState steps bit for bit as
/// Gymnasium does (with glibc's sin/cos, envs.md "Bit-exactness").
///
/// Reset draws the four entries uniformly in [-0.1, 0.1) from the project's seeded Rng (not
/// numpy's PCG64) and rounds them to float32, as Gymnasium's reset state is float32.

#include <array>
#include <string_view>

#include "core/envs/env_step.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::envs {

/// theta1 [rad]: first link from hanging straight down; theta2 [rad]: second link relative to the
/// first; dtheta1, dtheta2 [rad/s]. After a step both angles are in [-pi, pi].
struct AcrobotState {
  double theta1{0.0};
  double theta2{0.0};
  double dtheta1{0.0};
  double dtheta2{0.0};
};

class Acrobot {
 public:
  /// [cos theta1, sin theta1, cos theta2, sin theta2, dtheta1, dtheta2].
  static constexpr int kObsDim = 6;
  static constexpr int kNumActions = 3;  ///< 0, 1, 2: torque -1, 0, +1 [N m]
  static constexpr int kMaxSteps = 500;  ///< v1 time limit
  static constexpr int kStateDim = 4;
  static constexpr std::array<std::string_view, kStateDim> kStateFields{"theta1", "theta2",
                                                                        "dtheta1", "dtheta2"};

  /// A new episode: every entry ~ U[-0.1, 0.1), rounded to float32. Returns the observation.
  Eigen::VectorXf Reset(math::Rng& rng);

  /// One RK4 step of 0.2 s. action in {0, 1, 2} (std::invalid_argument otherwise). Terminated
  /// when -cos(theta1) - cos(theta1 + theta2) > 1 on the new state; reward 0.0 then, else -1.0.
  EnvStep Step(int action);

  AcrobotState State() const { return state_; }
  /// Sets the full state (any angles, any speeds) and the step count of the time limit (>= 0).
  void SetState(const AcrobotState& state, int steps = 0);
  /// The state as kStateFields-ordered values (kStateDim x 1).
  Eigen::VectorXd StateVector() const;
  /// SetState from kStateFields-ordered values; v must have kStateDim entries.
  void SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps = 0);
  int Steps() const { return steps_; }
  Eigen::VectorXf Observation() const;

 private:
  AcrobotState state_{};
  int steps_{0};
};

}  // namespace swarm::core::envs
