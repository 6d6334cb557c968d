// The ContinuousEnv registry and dispatch: every registered id, its sizes, bounds and rewards.
#include "core/envs/continuous_env.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace swarm::core::envs {
namespace {

struct Expected {
  std::string name;
  int obs_dim;
  double low;
  double high;
  std::vector<std::string_view> fields;
};

TEST(ContinuousEnvTest, RegistersEveryNameWithItsSizesAndBounds) {
  const std::vector<Expected> all = {
      {"MountainCarContinuous-v0", 2, -1.0, 1.0, {"position", "velocity"}},
      {"Pendulum-v1", 3, -2.0, 2.0, {"theta", "theta_dot"}},
      {"SparsePendulum-v1", 3, -2.0, 2.0, {"theta", "theta_dot"}},
      {"MoreSparsePendulum-v1", 3, -2.0, 2.0, {"theta", "theta_dot"}},
  };
  for (const Expected& e : all) {
    std::optional<ContinuousEnv> env = MakeContinuousEnv(e.name);
    ASSERT_TRUE(env.has_value()) << e.name;
    EXPECT_NE(std::string(ContinuousEnvNames()).find(e.name), std::string::npos);
    EXPECT_EQ(ObsDim(*env), e.obs_dim) << e.name;
    EXPECT_EQ(ActionDim(*env), 1) << e.name;
    EXPECT_EQ(ActionLow(*env), e.low) << e.name;
    EXPECT_EQ(ActionHigh(*env), e.high) << e.name;
    const std::span<const std::string_view> fields = StateFields(*env);
    EXPECT_EQ(std::vector<std::string_view>(fields.begin(), fields.end()), e.fields) << e.name;
    math::Rng rng(1);
    EXPECT_EQ(Reset(*env, rng).size(), e.obs_dim);
    SetStateVector(*env, Eigen::Vector2d(-0.5, 0.0));
    EXPECT_EQ(StateVector(*env), Eigen::Vector2d(-0.5, 0.0));
    EXPECT_EQ(Step(*env, Eigen::VectorXd::Constant(1, e.high)).observation.size(), e.obs_dim);
    EXPECT_THROW(Step(*env, Eigen::VectorXd::Zero(2)), std::invalid_argument) << e.name;
  }
  EXPECT_FALSE(MakeContinuousEnv("CartPole-v1").has_value());
  EXPECT_FALSE(MakeContinuousEnv("Pendulum-v0").has_value());
}

TEST(ContinuousEnvTest, RegistersHalfCheetahWithItsSizesBoundsAndState) {
  std::optional<ContinuousEnv> env = MakeContinuousEnv("HalfCheetah-v4");
  ASSERT_TRUE(env.has_value());
  EXPECT_NE(std::string(ContinuousEnvNames()).find("HalfCheetah-v4"), std::string::npos);
  EXPECT_EQ(ObsDim(*env), 17);
  EXPECT_EQ(ActionDim(*env), 6);
  EXPECT_EQ(ActionLow(*env), -1.0);
  EXPECT_EQ(ActionHigh(*env), 1.0);
  const std::span<const std::string_view> fields = StateFields(*env);
  ASSERT_EQ(fields.size(), 27u);
  EXPECT_EQ(fields[0], "rootx");
  EXPECT_EQ(fields[9], "rootx_dot");
  EXPECT_EQ(fields[26], "ffoot_warmstart");
  math::Rng rng(1);
  EXPECT_EQ(Reset(*env, rng).size(), 17);
  ContinuousEnv copy = *env;  // the variant copies deeply, as every other env
  const Eigen::VectorXd state = StateVector(*env);
  EXPECT_EQ(Step(copy, Eigen::VectorXd::Constant(6, 0.5)).observation.size(), 17);
  EXPECT_EQ(StateVector(*env), state);
  SetStateVector(*env, StateVector(copy));
  EXPECT_EQ(StateVector(*env), StateVector(copy));
  EXPECT_THROW(Step(*env, Eigen::VectorXd::Zero(1)), std::invalid_argument);
  EXPECT_FALSE(MakeContinuousEnv("HalfCheetah-v5").has_value());
}

double UprightReward(const std::string& name, double theta) {
  ContinuousEnv env = *MakeContinuousEnv(name);
  SetStateVector(env, Eigen::Vector2d(theta, 0.0));
  return Step(env, Eigen::VectorXd::Zero(1)).reward;
}

TEST(ContinuousEnvTest, PendulumVariantsDifferOnlyInTheReward) {
  EXPECT_NEAR(UprightReward("Pendulum-v1", 0.005), -(0.005 * 0.005), 1e-15);
  EXPECT_EQ(UprightReward("SparsePendulum-v1", 0.005), 1.0);
  EXPECT_EQ(UprightReward("MoreSparsePendulum-v1", 0.005), 0.0);
  EXPECT_EQ(UprightReward("MoreSparsePendulum-v1", 0.0005), 1.0);
  EXPECT_EQ(UprightReward("SparsePendulum-v1", 0.02), 0.0);
}

}  // namespace
}  // namespace swarm::core::envs
