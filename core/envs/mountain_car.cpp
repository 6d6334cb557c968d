#include "core/envs/mountain_car.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/envs/state_vector.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::envs {
namespace {

constexpr double kForce = 0.001;

}  // namespace

MountainCarState MoveMountainCar(double position, double velocity) {
  MountainCarState s;
  s.velocity = std::min(std::max(velocity, -kMountainCarMaxSpeed), kMountainCarMaxSpeed);
  s.position = position + s.velocity;
  s.position = std::min(std::max(s.position, kMountainCarMinPosition), kMountainCarMaxPosition);
  if (s.position == kMountainCarMinPosition && s.velocity < 0) s.velocity = 0.0;
  return s;
}

Eigen::VectorXf MountainCar::Reset(math::Rng& rng) {
  state_.position = math::SampleUniform(-0.6, -0.4, rng);
  state_.velocity = 0.0;
  steps_ = 0;
  return Observation();
}

EnvStep MountainCar::Step(int action) {
  if (action < 0 || action >= kNumActions) {
    throw std::invalid_argument("MountainCar: action must be 0, 1 or 2");
  }
  // envs.md: the push and gravity are summed first, then added to v (C library cos).
  const double dv = (action - 1) * kForce + std::cos(3 * state_.position) * -kMountainCarGravity;
  state_ = MoveMountainCar(state_.position, state_.velocity + dv);
  ++steps_;

  EnvStep out;
  out.terminated = state_.position >= kGoalPosition && state_.velocity >= 0;
  out.reward = -1.0;
  out.truncated = steps_ >= kMaxSteps;
  out.observation = Observation();
  return out;
}

void MountainCar::SetState(const MountainCarState& state, int steps) {
  if (steps < 0) throw std::invalid_argument("MountainCar::SetState: steps must be >= 0");
  state_ = state;
  steps_ = steps;
}

Eigen::VectorXd MountainCar::StateVector() const {
  return Eigen::Vector2d(state_.position, state_.velocity);
}

void MountainCar::SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps) {
  CheckStateSize(v, kStateDim, "MountainCar");
  SetState({v(0), v(1)}, steps);
}

Eigen::VectorXf MountainCar::Observation() const {
  Eigen::VectorXf obs(kObsDim);
  obs << static_cast<float>(state_.position), static_cast<float>(state_.velocity);
  return obs;
}

}  // namespace swarm::core::envs
