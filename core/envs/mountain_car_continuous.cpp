#include "core/envs/mountain_car_continuous.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/envs/state_vector.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::envs {
namespace {

constexpr double kPower = 0.0015;
constexpr double kGoalReward = 100.0;

double Float32(double x) { return static_cast<double>(static_cast<float>(x)); }

}  // namespace

Eigen::VectorXf MountainCarContinuous::Reset(math::Rng& rng) {
  state_.position = math::SampleUniform(-0.6, -0.4, rng);
  state_.velocity = 0.0;
  steps_ = 0;
  return Observation();
}

EnvStep MountainCarContinuous::Step(const Eigen::Ref<const Eigen::VectorXd>& action) {
  if (action.size() != kActionDim || !std::isfinite(action(0))) {
    throw std::invalid_argument("MountainCarContinuous: the action must be one finite number");
  }
  const double a = action(0);
  const double force = std::min(std::max(a, kActionLow), kActionHigh);
  const double dv = force * kPower - kMountainCarGravity * std::cos(3 * state_.position);
  const MountainCarState next = MoveMountainCar(state_.position, state_.velocity + dv);
  ++steps_;

  EnvStep out;
  out.terminated = next.position >= kGoalPosition && next.velocity >= 0;
  out.reward = (out.terminated ? kGoalReward : 0.0) - (a * a) * 0.1;
  out.truncated = steps_ >= kMaxSteps;
  state_ = {Float32(next.position), Float32(next.velocity)};
  out.observation = Observation();
  return out;
}

void MountainCarContinuous::SetState(const MountainCarState& state, int steps) {
  if (steps < 0) throw std::invalid_argument("MountainCarContinuous::SetState: steps must be >= 0");
  state_ = state;
  steps_ = steps;
}

Eigen::VectorXd MountainCarContinuous::StateVector() const {
  return Eigen::Vector2d(state_.position, state_.velocity);
}

void MountainCarContinuous::SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps) {
  CheckStateSize(v, kStateDim, "MountainCarContinuous");
  SetState({v(0), v(1)}, steps);
}

Eigen::VectorXf MountainCarContinuous::Observation() const {
  Eigen::VectorXf obs(kObsDim);
  obs << static_cast<float>(state_.position), static_cast<float>(state_.velocity);
  return obs;
}

}  // namespace swarm::core::envs
