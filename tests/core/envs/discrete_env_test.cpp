// The DiscreteEnv registry and dispatch: every registered id, its sizes, threshold and state.
#include "core/envs/discrete_env.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace swarm::core::envs {
namespace {

struct Expected {
  std::string name;
  int obs_dim;
  int num_actions;
  double threshold;
  std::vector<std::string_view> fields;
};

TEST(DiscreteEnvTest, RegistersTheGymnasiumIdsWithTheirSizes) {
  const std::vector<Expected> all = {
      {"CartPole-v1", 4, 2, 475.0, {"x", "x_dot", "theta", "theta_dot"}},
      {"Acrobot-v1", 6, 3, -100.0, {"theta1", "theta2", "dtheta1", "dtheta2"}},
      {"MountainCar-v0", 2, 3, -110.0, {"position", "velocity"}},
  };
  for (const Expected& e : all) {
    std::optional<DiscreteEnv> env = MakeDiscreteEnv(e.name);
    ASSERT_TRUE(env.has_value()) << e.name;
    EXPECT_NE(std::string(DiscreteEnvNames()).find(e.name), std::string::npos);
    EXPECT_EQ(ObsDim(*env), e.obs_dim) << e.name;
    EXPECT_EQ(NumActions(*env), e.num_actions) << e.name;
    EXPECT_EQ(RewardThreshold(*env), e.threshold) << e.name;
    const std::span<const std::string_view> fields = StateFields(*env);
    EXPECT_EQ(std::vector<std::string_view>(fields.begin(), fields.end()), e.fields) << e.name;

    math::Rng rng(1);
    EXPECT_EQ(Reset(*env, rng).size(), e.obs_dim);
    const Eigen::VectorXd start =
        Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(e.fields.size()), -0.3, 0.02);
    SetStateVector(*env, start);
    EXPECT_EQ(StateVector(*env), start) << e.name;
    EXPECT_EQ(Step(*env, 0).observation.size(), e.obs_dim);
    EXPECT_THROW(Step(*env, e.num_actions), std::invalid_argument) << e.name;
    EXPECT_THROW(SetStateVector(*env, Eigen::VectorXd::Zero(7)), std::invalid_argument);
  }
  EXPECT_FALSE(MakeDiscreteEnv("Pendulum-v1").has_value());
  EXPECT_FALSE(MakeDiscreteEnv("cartpole-v1").has_value());
}

TEST(DiscreteEnvTest, RegistersDoorKeyAndLunarLander) {
  for (const char* name : {"DoorKey-5x5", "MiniGrid-DoorKey-5x5-v0", "DoorKey-6x6", "DoorKey-8x8",
                           "MiniGrid-DoorKey-16x16-v0", "LunarLander-v2"}) {
    std::optional<DiscreteEnv> env = MakeDiscreteEnv(name);
    ASSERT_TRUE(env.has_value()) << name;
    const bool door_key = std::holds_alternative<DoorKey>(*env);
    EXPECT_EQ(ObsDim(*env), door_key ? 15 : 8) << name;
    EXPECT_EQ(NumActions(*env), door_key ? 7 : 4) << name;
    EXPECT_EQ(RewardThreshold(*env), door_key ? 0.9 : 200.0) << name;
    EXPECT_EQ(StateFields(*env).size(), door_key ? 10u : 36u) << name;
    math::Rng rng(2);
    EXPECT_EQ(Reset(*env, rng).size(), ObsDim(*env));
    const Eigen::VectorXd state = StateVector(*env);
    DiscreteEnv copy = *env;
    SetStateVector(copy, state);
    EXPECT_EQ(StateVector(copy), state) << name;
    EXPECT_EQ(Step(copy, 0).observation.size(), ObsDim(*env));
    EXPECT_THROW(Step(*env, NumActions(*env)), std::invalid_argument) << name;
  }
  EXPECT_EQ(std::get<DoorKey>(*MakeDiscreteEnv("DoorKey-8x8")).Size(), 8);
  EXPECT_EQ(std::get<DoorKey>(*MakeDiscreteEnv("MiniGrid-DoorKey-16x16-v0")).Size(), 16);
  EXPECT_FALSE(MakeDiscreteEnv("DoorKey-7x7").has_value());
  EXPECT_FALSE(MakeDiscreteEnv("LunarLander-v3").has_value());
}

TEST(DiscreteEnvTest, SetStateVectorRestartsTheTimeLimit) {
  DiscreteEnv env = *MakeDiscreteEnv("MountainCar-v0");
  SetStateVector(env, Eigen::Vector2d(-0.5, 0.0));
  for (int k = 1; k < 200; ++k) ASSERT_FALSE(Step(env, 1).truncated) << k;
  EXPECT_TRUE(Step(env, 1).truncated);
  SetStateVector(env, Eigen::Vector2d(-0.5, 0.0));
  EXPECT_FALSE(Step(env, 1).truncated);
}

// DiscreteStateKey: DoorKey states differ in key exactly when they differ in anything but
// step_count; the continuous-state envs have none.
TEST(DiscreteEnvTest, DiscreteStateKeyIdentifiesDoorKeyStatesButNotTheirTime) {
  DiscreteEnv env = *MakeDiscreteEnv("DoorKey-5x5");
  math::Rng rng(3);
  Reset(env, rng);
  const std::optional<std::uint64_t> start = DiscreteStateKey(env);
  ASSERT_TRUE(start.has_value());
  Eigen::VectorXd v = StateVector(env);
  v[v.size() - 1] += 7;  // step_count only
  SetStateVector(env, v);
  EXPECT_EQ(DiscreteStateKey(env), start);
  Step(env, kTurnLeft);  // the agent's direction changes
  const std::optional<std::uint64_t> turned = DiscreteStateKey(env);
  EXPECT_NE(turned, start);
  for (int i = 0; i < 3; ++i) Step(env, kTurnLeft);  // a full turn: the start pose again
  EXPECT_EQ(DiscreteStateKey(env), start);
  DiscreteEnv cartpole = *MakeDiscreteEnv("CartPole-v1");
  Reset(cartpole, rng);
  EXPECT_FALSE(DiscreteStateKey(cartpole).has_value());
}

}  // namespace
}  // namespace swarm::core::envs
