// DDPG / BDDPG (core/learning/ddpg_agent.hpp): the critic's action gradient against finite
// differences, the Thompson weight samples' moments, learning the optimal action of a 1-D
// contextual continuous bandit, and determinism per seed.
#include "core/learning/ddpg_agent.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <vector>

#include "core/math/sampling.hpp"

namespace swarm::core::learning {
namespace {

DdpgConfig SmallConfig(bool bayesian) {
  DdpgConfig c;
  c.hidden_sizes = {32, 32};
  c.learning_starts = 64;
  c.replay_capacity = 5000;
  c.actor_lr = math::ConstantLr{1e-3};
  c.critic_lr = math::ConstantLr{2e-3};
  c.tau = 0.05;
  c.discount = 0.0;  // one-step task: Q = E[r]
  c.noise_start = 0.5;
  c.noise_end = 0.1;
  c.noise_anneal_steps = 1500;
  c.bayesian = bayesian;
  c.refit_interval = 100;
  c.refit_samples = 1000;
  return c;
}

// Contextual bandit: x ~ U[-1, 1], action a in [-1, 1], reward -(a - 0.5 x)^2, every step
// terminal. The optimal policy is mu(x) = 0.5 x.
double Reward(double x, double a) { return -(a - 0.5 * x) * (a - 0.5 * x); }

void TrainOnBandit(DdpgAgent* agent, int steps, math::Rng& env_rng, math::Rng& act_rng,
                   math::Rng& learn_rng) {
  Eigen::VectorXf obs(1);
  for (int t = 0; t < steps; ++t) {
    obs(0) = static_cast<float>(math::SampleUniform(-1.0, 1.0, env_rng));
    const Eigen::VectorXd a = agent->Act(obs, act_rng);
    agent->Observe(obs, a, Reward(obs(0), a(0)), obs, true, learn_rng);
  }
}

TEST(DdpgAgent, ActionGradientMatchesFiniteDifferences) {
  math::Rng init(7);
  DdpgAgent agent(3, 2, -2.0, 2.0, SmallConfig(false), init);
  math::Rng rng(8);
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXf obs(3);
    for (int i = 0; i < 3; ++i) obs(i) = static_cast<float>(math::SampleUniform(-1, 1, rng));
    Eigen::VectorXd a(2);
    for (int i = 0; i < 2; ++i) a(i) = math::SampleUniform(-2, 2, rng);
    const Eigen::VectorXd g = DdpgAgent::ActionGradient(agent.Critic(), obs, a);
    ASSERT_EQ(g.size(), 2);
    for (int i = 0; i < 2; ++i) {
      // Central difference in float; a ReLU kink inside [a - h, a + h] shows as one-sided
      // differences that disagree, and that point is skipped.
      const double h = 2e-3;
      Eigen::VectorXd up = a, down = a;
      up(i) += h;
      down(i) -= h;
      const double q0 = agent.CriticValue(obs, a);
      const double forward = (agent.CriticValue(obs, up) - q0) / h;
      const double backward = (q0 - agent.CriticValue(obs, down)) / h;
      if (std::abs(forward - backward) > 1e-3 * std::max(1.0, std::abs(forward))) continue;
      EXPECT_NEAR(g(i), 0.5 * (forward + backward), 1e-3 * std::max(1.0, std::abs(forward)))
          << "trial " << trial;
      ++checked;
    }
  }
  EXPECT_GE(checked, 30);  // kinks are rare
}

TEST(DdpgAgent, PosteriorSamplesHaveThePosteriorMeanAndCovariance) {
  DdpgConfig c = SmallConfig(true);
  c.hidden_sizes = {16, 4};
  math::Rng init(1), env_rng(2), act_rng(3), learn_rng(4);
  DdpgAgent agent(1, 1, -1.0, 1.0, c, init);
  TrainOnBandit(&agent, 300, env_rng, act_rng, learn_rng);
  ASSERT_GE(agent.Refits(), 1);
  const math::BayesLinReg& post = agent.Posterior();
  const int d = post.Dim();
  ASSERT_EQ(d, 4);
  // Marginal covariance b/(a-1) Lambda^-1.
  const Eigen::MatrixXd chol = post.PrecisionCholesky().triangularView<Eigen::Lower>();
  const Eigen::MatrixXd lambda = chol * chol.transpose();
  const Eigen::MatrixXd cov = post.B() / (post.A() - 1.0) * lambda.inverse();
  math::Rng rng(99);
  const int n = 40000;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(d);
  Eigen::MatrixXd outer = Eigen::MatrixXd::Zero(d, d);
  Eigen::VectorXd w;
  for (int k = 0; k < n; ++k) {
    post.SampleWeights(rng, &w);
    sum += w;
    outer += w * w.transpose();
  }
  const Eigen::VectorXd mean = sum / n;
  const Eigen::MatrixXd sample_cov = outer / n - mean * mean.transpose();
  for (int i = 0; i < d; ++i) {
    const double se = std::sqrt(cov(i, i) / n);
    EXPECT_NEAR(mean(i), post.Mean()(i), 5 * se) << i;
    for (int j = 0; j < d; ++j) {
      EXPECT_NEAR(sample_cov(i, j), cov(i, j), 0.06 * std::sqrt(cov(i, i) * cov(j, j)))
          << i << "," << j;
    }
  }
}

// BDDPG holds a critic draw for draw_interval train steps and draws afresh after a refit: with
// one train step per environment step, draw_interval 8 and a refit whenever the replay size is a
// multiple of 36, the draw changes every 8 train steps and at each refit.
TEST(DdpgAgent, BddpgHoldsItsCriticDrawForTheDrawInterval) {
  DdpgConfig c = SmallConfig(true);
  c.draw_interval = 8;
  c.refit_interval = 36;
  c.draw_scale = math::PosteriorScale::kUnit;
  math::Rng init(21), env_rng(22), act_rng(23), learn_rng(24);
  DdpgAgent agent(1, 1, -1.0, 1.0, c, init);
  Eigen::VectorXf obs(1);
  Eigen::VectorXd previous;
  std::vector<int> changes;  // train steps (counted from the first) at which the draw changed
  int train_step = 0;
  for (int t = 0; t < 64 + 120; ++t) {
    obs(0) = static_cast<float>(math::SampleUniform(-1.0, 1.0, env_rng));
    const Eigen::VectorXd a = agent.Act(obs, act_rng);
    agent.Observe(obs, a, Reward(obs(0), a(0)), obs, true, learn_rng);
    if (agent.CriticDraw().size() == 0) continue;  // before learning_starts
    if (previous.size() > 0 && agent.CriticDraw() != previous) changes.push_back(train_step);
    previous = agent.CriticDraw();
    ++train_step;
  }
  // Train step k follows the (64 + k)-th transition; refits at replay sizes 64 (the first), 72,
  // 108, 144 and 180, i.e. train steps 0, 8, 44, 80 and 116.
  const std::vector<int> expected{8, 16, 24, 32, 40, 44, 52, 60, 68, 76, 80, 88, 96, 104, 112, 116};
  EXPECT_EQ(changes, expected);
}

class DdpgBandit : public ::testing::TestWithParam<bool> {};

TEST_P(DdpgBandit, FindsTheOptimalActionOfAContextualBandit) {
  math::Rng init(11), env_rng(12), act_rng(13), learn_rng(14);
  DdpgAgent agent(1, 1, -1.0, 1.0, SmallConfig(GetParam()), init);
  TrainOnBandit(&agent, 6000, env_rng, act_rng, learn_rng);
  EXPECT_EQ(agent.NonfiniteSteps(), 0);
  for (double x : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    Eigen::VectorXf obs(1);
    obs(0) = static_cast<float>(x);
    EXPECT_NEAR(agent.Greedy(obs)(0), 0.5 * x, 0.1) << "x = " << x;
  }
}

INSTANTIATE_TEST_SUITE_P(DdpgAndBddpg, DdpgBandit, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Bddpg" : "Ddpg"; });

Eigen::VectorXf ActorAfterTraining(bool bayesian, std::uint64_t seed) {
  math::Rng init = math::MakeRng(seed, {1}), env_rng = math::MakeRng(seed, {2}),
            act_rng = math::MakeRng(seed, {3}), learn_rng = math::MakeRng(seed, {4});
  DdpgAgent agent(1, 1, -1.0, 1.0, SmallConfig(bayesian), init);
  TrainOnBandit(&agent, 400, env_rng, act_rng, learn_rng);
  return agent.Actor().Params();
}

TEST(DdpgAgent, TrainingIsDeterministicPerSeed) {
  for (bool bayesian : {false, true}) {
    const Eigen::VectorXf a = ActorAfterTraining(bayesian, 5);
    EXPECT_EQ(a, ActorAfterTraining(bayesian, 5)) << bayesian;
    EXPECT_NE(a, ActorAfterTraining(bayesian, 6)) << bayesian;
  }
}

TEST(DdpgAgent, RejectsBadConfigAndBox) {
  math::Rng init(1);
  DdpgConfig c = SmallConfig(false);
  c.tau = 0.0;
  EXPECT_THROW(Validate(c), std::invalid_argument);
  c = SmallConfig(false);
  c.learning_starts = 1;
  EXPECT_THROW(Validate(c), std::invalid_argument);
  EXPECT_THROW(DdpgAgent(1, 1, 1.0, -1.0, SmallConfig(false), init), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::learning
