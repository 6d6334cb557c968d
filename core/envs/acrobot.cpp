#include "core/envs/acrobot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/envs/state_vector.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::envs {
namespace {

constexpr double kPi = std::numbers::pi;
// envs.md "Acrobot-v1": link lengths [m], masses [kg], centres of mass [m], inertias [kg m^2].
constexpr double kL1 = 1.0;
constexpr double kM1 = 1.0;
constexpr double kM2 = 1.0;
constexpr double kLc1 = 0.5;
constexpr double kLc2 = 0.5;
constexpr double kI1 = 1.0;
constexpr double kI2 = 1.0;
constexpr double kG = 9.8;
constexpr double kDt = 0.2;  // [s]
constexpr double kMaxVel1 = 4 * kPi;
constexpr double kMaxVel2 = 9 * kPi;
constexpr std::array<double, Acrobot::kNumActions> kTorque{-1.0, 0.0, 1.0};

// (theta1, theta2, dtheta1, dtheta2); the torque rides along as a constant.
using Vec4 = std::array<double, 4>;

// d/dt of the state under torque tau: the "book" equations, in the spec's order of operations.
Vec4 Derivative(const Vec4& s, double tau) {
  const double theta1 = s[0];
  const double theta2 = s[1];
  const double dtheta1 = s[2];
  const double dtheta2 = s[3];
  const double d1 = kM1 * (kLc1 * kLc1) +
                    kM2 * (kL1 * kL1 + kLc2 * kLc2 + 2 * kL1 * kLc2 * std::cos(theta2)) + kI1 + kI2;
  const double d2 = kM2 * (kLc2 * kLc2 + kL1 * kLc2 * std::cos(theta2)) + kI2;
  const double phi2 = kM2 * kLc2 * kG * std::cos(theta1 + theta2 - kPi / 2.0);
  const double phi1 = -kM2 * kL1 * kLc2 * (dtheta2 * dtheta2) * std::sin(theta2) -
                      2 * kM2 * kL1 * kLc2 * dtheta2 * dtheta1 * std::sin(theta2) +
                      (kM1 * kLc1 + kM2 * kL1) * kG * std::cos(theta1 - kPi / 2.0) + phi2;
  const double ddtheta2 =
      (tau + d2 / d1 * phi1 - kM2 * kL1 * kLc2 * (dtheta1 * dtheta1) * std::sin(theta2) - phi2) /
      (kM2 * (kLc2 * kLc2) + kI2 - (d2 * d2) / d1);
  const double ddtheta1 = -(d2 * ddtheta2 + phi1) / d1;
  return {dtheta1, dtheta2, ddtheta1, ddtheta2};
}

// y + h k, element by element.
Vec4 Offset(const Vec4& y, double h, const Vec4& k) {
  return {y[0] + h * k[0], y[1] + h * k[1], y[2] + h * k[2], y[3] + h * k[3]};
}

// One classical RK4 step of length kDt (envs.md: the weighted sum is taken left to right).
Vec4 Rk4(const Vec4& y, double tau) {
  const double half = kDt / 2.0;
  const Vec4 k1 = Derivative(y, tau);
  const Vec4 k2 = Derivative(Offset(y, half, k1), tau);
  const Vec4 k3 = Derivative(Offset(y, half, k2), tau);
  const Vec4 k4 = Derivative(Offset(y, kDt, k3), tau);
  Vec4 out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = y[i] + kDt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return out;
}

// Into [-pi, pi] by whole turns; exactly +-pi stays where it is (strict comparisons).
double Wrap(double x) {
  const double turn = kPi - -kPi;
  while (x > kPi) x = x - turn;
  while (x < -kPi) x = x + turn;
  return x;
}

}  // namespace

Eigen::VectorXf Acrobot::Reset(math::Rng& rng) {
  // The float32 rounding of Gymnasium's reset state.
  const auto draw = [&rng] {
    return static_cast<double>(static_cast<float>(math::SampleUniform(-0.1, 0.1, rng)));
  };
  state_.theta1 = draw();
  state_.theta2 = draw();
  state_.dtheta1 = draw();
  state_.dtheta2 = draw();
  steps_ = 0;
  return Observation();
}

EnvStep Acrobot::Step(int action) {
  if (action < 0 || action >= kNumActions) {
    throw std::invalid_argument("Acrobot: action must be 0, 1 or 2");
  }
  const Vec4 y{state_.theta1, state_.theta2, state_.dtheta1, state_.dtheta2};
  const Vec4 next = Rk4(y, kTorque[static_cast<std::size_t>(action)]);
  state_.theta1 = Wrap(next[0]);
  state_.theta2 = Wrap(next[1]);
  state_.dtheta1 = std::min(std::max(next[2], -kMaxVel1), kMaxVel1);
  state_.dtheta2 = std::min(std::max(next[3], -kMaxVel2), kMaxVel2);
  ++steps_;

  EnvStep out;
  out.terminated = -std::cos(state_.theta1) - std::cos(state_.theta2 + state_.theta1) > 1.0;
  out.reward = out.terminated ? 0.0 : -1.0;
  out.truncated = steps_ >= kMaxSteps;
  out.observation = Observation();
  return out;
}

void Acrobot::SetState(const AcrobotState& state, int steps) {
  if (steps < 0) throw std::invalid_argument("Acrobot::SetState: steps must be >= 0");
  state_ = state;
  steps_ = steps;
}

Eigen::VectorXd Acrobot::StateVector() const {
  return Eigen::Vector4d(state_.theta1, state_.theta2, state_.dtheta1, state_.dtheta2);
}

void Acrobot::SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps) {
  CheckStateSize(v, kStateDim, "Acrobot");
  SetState({v(0), v(1), v(2), v(3)}, steps);
}

Eigen::VectorXf Acrobot::Observation() const {
  Eigen::VectorXf obs(kObsDim);
  obs << static_cast<float>(std::cos(state_.theta1)), static_cast<float>(std::sin(state_.theta1)),
      static_cast<float>(std::cos(state_.theta2)), static_cast<float>(std::sin(state_.theta2)),
      static_cast<float>(state_.dtheta1), static_cast<float>(state_.dtheta2);
  return obs;
}

}  // namespace swarm::core::envs
