#include "core/envs/cartpole.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/envs/state_vector.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::envs {
namespace {

// Gymnasium's constants, derived in the same order as its constructor.
constexpr double kGravity = 9.8;
constexpr double kMassCart = 1.0;
constexpr double kMassPole = 0.1;
constexpr double kTotalMass = kMassPole + kMassCart;
constexpr double kLength = 0.5;  // half the pole length
constexpr double kPoleMassLength = kMassPole * kLength;
constexpr double kForceMag = 10.0;
constexpr double kTau = 0.02;
constexpr double kThetaThreshold = 12 * 2 * std::numbers::pi / 360;
constexpr double kXThreshold = 2.4;

}  // namespace

CartPoleState DrawCartPoleStart(math::Rng& rng) {
  CartPoleState s;
  s.x = math::SampleUniform(-0.05, 0.05, rng);
  s.x_dot = math::SampleUniform(-0.05, 0.05, rng);
  s.theta = math::SampleUniform(-0.05, 0.05, rng);
  s.theta_dot = math::SampleUniform(-0.05, 0.05, rng);
  return s;
}

Eigen::VectorXf CartPole::Reset(math::Rng& rng) {
  state_ = DrawCartPoleStart(rng);
  steps_ = 0;
  terminated_ = false;
  return Observation();
}

CartPoleState CartPoleDynamics(const CartPoleState& s, int action) {
  const double force = action == 1 ? kForceMag : -kForceMag;
  const double costheta = std::cos(s.theta);
  const double sintheta = std::sin(s.theta);
  // envs.md "CartPole-v1", in Gymnasium's order of operations.
  const double temp =
      (force + kPoleMassLength * (s.theta_dot * s.theta_dot) * sintheta) / kTotalMass;
  const double thetaacc = (kGravity * sintheta - costheta * temp) /
                          (kLength * (4.0 / 3.0 - kMassPole * (costheta * costheta) / kTotalMass));
  const double xacc = temp - kPoleMassLength * thetaacc * costheta / kTotalMass;
  // Explicit Euler: positions move with the old velocities.
  return {s.x + kTau * s.x_dot, s.x_dot + kTau * xacc, s.theta + kTau * s.theta_dot,
          s.theta_dot + kTau * thetaacc};
}

bool CartPoleOutOfBounds(const CartPoleState& s) {
  return s.x < -kXThreshold || s.x > kXThreshold || s.theta < -kThetaThreshold ||
         s.theta > kThetaThreshold;
}

EnvStep CartPole::Step(int action) {
  if (action != 0 && action != 1) throw std::invalid_argument("CartPole: action must be 0 or 1");
  state_ = CartPoleDynamics(state_, action);
  ++steps_;

  EnvStep out;
  const bool was_terminated = terminated_;
  terminated_ = CartPoleOutOfBounds(state_);
  out.reward = was_terminated ? 0.0 : 1.0;
  out.terminated = terminated_;
  out.truncated = steps_ >= kMaxSteps;
  out.observation = Observation();
  return out;
}

void CartPole::SetState(const CartPoleState& state, int steps) {
  if (steps < 0) throw std::invalid_argument("CartPole::SetState: steps must be >= 0");
  state_ = state;
  steps_ = steps;
  terminated_ = false;
}

Eigen::VectorXd CartPole::StateVector() const {
  return Eigen::Vector4d(state_.x, state_.x_dot, state_.theta, state_.theta_dot);
}

void CartPole::SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps) {
  CheckStateSize(v, kStateDim, "CartPole");
  SetState({v(0), v(1), v(2), v(3)}, steps);
}

Eigen::VectorXf CartPole::Observation() const {
  Eigen::VectorXf obs(kObsDim);
  obs << static_cast<float>(state_.x), static_cast<float>(state_.x_dot),
      static_cast<float>(state_.theta), static_cast<float>(state_.theta_dot);
  return obs;
}

}  // namespace swarm::core::envs
