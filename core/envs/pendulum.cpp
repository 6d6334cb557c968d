#include "core/envs/pendulum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/envs/state_vector.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::envs {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 10.0;        // [m/s^2]
constexpr double kM = 1.0;         // [kg]
constexpr double kL = 1.0;         // [m]
constexpr double kDt = 0.05;       // [s]
constexpr double kMaxSpeed = 8.0;  // [rad/s]

}  // namespace

double WrapPendulumAngle(double theta) {
  const double period = 2 * kPi;
  double mod = std::fmod(theta + kPi, period);
  // Floor modulo: a negative remainder takes one period (the result's sign follows the period).
  if (mod < 0.0) mod += period;
  return mod - kPi;
}

Pendulum::Pendulum(const PendulumConfig& config) : config_(config) {
  if (config_.upright_radius &&
      !(std::isfinite(*config_.upright_radius) && *config_.upright_radius > 0.0)) {
    throw std::invalid_argument("Pendulum: upright_radius must be finite and > 0");
  }
}

Eigen::VectorXf Pendulum::Reset(math::Rng& rng) {
  state_.theta = math::SampleUniform(-kPi, kPi, rng);
  state_.theta_dot = math::SampleUniform(-1.0, 1.0, rng);
  steps_ = 0;
  return Observation();
}

double Pendulum::Reward(double u) const {
  const double angle = WrapPendulumAngle(state_.theta);
  if (config_.upright_radius) return std::abs(angle) <= *config_.upright_radius ? 1.0 : 0.0;
  return -(angle * angle + 0.1 * (state_.theta_dot * state_.theta_dot) + 0.001 * (u * u));
}

EnvStep Pendulum::Step(const Eigen::Ref<const Eigen::VectorXd>& action) {
  if (action.size() != kActionDim || !std::isfinite(action(0))) {
    throw std::invalid_argument("Pendulum: the action must be one finite number");
  }
  const double u = std::min(std::max(action(0), kActionLow), kActionHigh);
  EnvStep out;
  out.reward = Reward(u);
  // Semi-implicit Euler: the angle moves with the new speed.
  const double theta_dot =
      state_.theta_dot +
      (3 * kG / (2 * kL) * std::sin(state_.theta) + 3.0 / (kM * (kL * kL)) * u) * kDt;
  state_.theta_dot = std::min(std::max(theta_dot, -kMaxSpeed), kMaxSpeed);
  state_.theta = state_.theta + state_.theta_dot * kDt;
  ++steps_;
  out.truncated = steps_ >= kMaxSteps;
  out.observation = Observation();
  return out;
}

void Pendulum::SetState(const PendulumState& state, int steps) {
  if (steps < 0) throw std::invalid_argument("Pendulum::SetState: steps must be >= 0");
  state_ = state;
  steps_ = steps;
}

Eigen::VectorXd Pendulum::StateVector() const {
  return Eigen::Vector2d(state_.theta, state_.theta_dot);
}

void Pendulum::SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps) {
  CheckStateSize(v, kStateDim, "Pendulum");
  SetState({v(0), v(1)}, steps);
}

Eigen::VectorXf Pendulum::Observation() const {
  Eigen::VectorXf obs(kObsDim);
  obs << static_cast<float>(std::cos(state_.theta)), static_cast<float>(std::sin(state_.theta)),
      static_cast<float>(state_.theta_dot);
  return obs;
}

}  // namespace swarm::core::envs
