// The C51 learner and its posteriors on a toy MDP with known action values.
#include "core/learning/q_learner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/learning/q_actor.hpp"

namespace swarm::core::learning {
namespace {

// A chain of kStates states (one-hot observations). Action 0 moves right; from the last state it
// ends the episode with reward 1. Action 1 ends the episode at once with reward 0.2. With
// discount g, Q*(s, 0) = g^(kStates - 1 - s) and Q*(s, 1) = 0.2.
constexpr int kStates = 4;
constexpr double kGamma = 0.9;

Eigen::VectorXf OneHot(int s) {
  Eigen::VectorXf x = Eigen::VectorXf::Zero(kStates);
  x[s] = 1.0f;
  return x;
}

Transition ChainTransition(int s, int a) {
  Transition t;
  t.obs = OneHot(s);
  t.action = a;
  if (a == 1) {
    t.reward = 0.2;
    t.terminal = true;
    t.next_obs = OneHot(s);
  } else if (s == kStates - 1) {
    t.reward = 1.0;
    t.terminal = true;
    t.next_obs = OneHot(s);
  } else {
    t.reward = 0.0;
    t.next_obs = OneHot(s + 1);
  }
  return t;
}

double TrueQ(int s, int a) { return a == 1 ? 0.2 : std::pow(kGamma, kStates - 1 - s); }

QLearnerConfig ChainConfig() {
  QLearnerConfig c;
  c.network.hidden_sizes = {32, 32};
  c.network.support = {51, -0.5, 1.5};
  c.discount = kGamma;
  c.batch_size = 32;
  c.replay_capacity = 1000;
  c.lr = math::ConstantLr{3e-3};
  c.prior.lambda_prior = 0.1;
  return c;
}

TEST(QLearner, LearnsTheChainValuesInItsDistributionsAndPosteriors) {
  math::Rng init(7);
  QLearner learner(kStates, 2, ChainConfig(), init);
  // Every (state, action) pair, repeated: the replay holds the whole MDP.
  for (int rep = 0; rep < 50; ++rep) {
    for (int s = 0; s < kStates; ++s) {
      for (int a = 0; a < 2; ++a) learner.Add(ChainTransition(s, a));
    }
  }
  math::Rng rng(11);
  for (int round = 0; round < 30; ++round) {
    learner.Train(100, rng);
    learner.Publish();
  }
  const QPolicySnapshot& model = learner.Latest();
  EXPECT_EQ(model.version, 30u);
  DistributionalQNetwork net(model.network, 2, model.support);
  QForward f;
  QActor greedy(MdpGreedy{});
  greedy.Install(model);
  for (int s = 0; s < kStates; ++s) {
    net.Forward(OneHot(s), &f);
    for (int a = 0; a < 2; ++a) {
      EXPECT_NEAR(f.means(a, 0), TrueQ(s, a), 0.05) << "C51 mean, state " << s << " action " << a;
      math::BayesLinReg posterior(model.prior);
      posterior.SetState(model.posteriors[static_cast<std::size_t>(a)]);
      const Eigen::VectorXd phi = f.Features().col(0).cast<double>();
      EXPECT_NEAR(posterior.PredictMean(phi), TrueQ(s, a), 0.05)
          << "posterior mean, state " << s << " action " << a;
    }
    // Moving right is optimal everywhere (0.9^3 = 0.729 > 0.2).
    EXPECT_EQ(greedy.Act(OneHot(s), rng), 0) << "state " << s;
  }
}

TEST(QLearner, TerminalTransitionsDoNotBootstrap) {
  // A single terminal transition with reward 0.5 repeated: the distribution of its action must
  // concentrate at 0.5 whatever the (untrained) next-state distribution says.
  QLearnerConfig c = ChainConfig();
  c.bayesian = false;
  math::Rng init(3);
  QLearner learner(kStates, 2, c, init);
  Transition t = ChainTransition(0, 1);
  t.reward = 0.5;
  for (int i = 0; i < 64; ++i) learner.Add(t);
  math::Rng rng(5);
  learner.Train(400, rng);
  learner.Publish();
  DistributionalQNetwork net(learner.Latest().network, 2, learner.Latest().support);
  QForward f;
  net.Forward(OneHot(0), &f);
  EXPECT_NEAR(f.means(1, 0), 0.5, 0.02);
  EXPECT_TRUE(learner.Latest().posteriors.empty());
}

TEST(QLearner, TrainWithoutDataDoesNothingAndPublishBumpsTheVersion) {
  math::Rng init(1);
  QLearner learner(kStates, 2, ChainConfig(), init);
  math::Rng rng(2);
  EXPECT_EQ(learner.Train(10, rng).steps, 0);
  EXPECT_EQ(learner.Latest().version, 0u);
  ASSERT_EQ(learner.Latest().posteriors.size(), 2u);
  EXPECT_EQ(learner.Latest().posteriors[0].count, 0);
  EXPECT_EQ(learner.Publish().version, 1u);
}

TEST(QLearner, RejectsOutOfRangeActionsAndBadObservations) {
  math::Rng init(1);
  QLearner learner(kStates, 2, ChainConfig(), init);
  Transition t = ChainTransition(0, 0);
  t.action = 2;
  EXPECT_THROW(learner.Add(t), std::invalid_argument);
  t = ChainTransition(0, 0);
  t.obs = Eigen::VectorXf::Zero(kStates + 1);
  EXPECT_THROW(learner.Add(t), std::invalid_argument);
  t = ChainTransition(0, 0);
  t.reward = std::nan("");
  EXPECT_THROW(learner.Add(t), std::invalid_argument);
}

TEST(QLearner, RefitThreadsLeaveThePosteriorsUnchanged) {
  // Five actions, 6000 random transitions (over 1024 slots per action, so the refit's chunks
  // split), refit with 1, 2, 3 and 8 threads (more than actions): every posterior must be the
  // same bit for bit, and refit_threads 0 is refused.
  static constexpr int kActions = 5;
  static constexpr int kObs = 6;
  auto fill = [](QLearner* learner) {
    math::Rng rng(13);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    auto draw = [&] {
      Eigen::VectorXf x(kObs);
      for (int k = 0; k < kObs; ++k) x[k] = unit(rng);
      return x;
    };
    for (int i = 0; i < 6000; ++i) {
      Transition t;
      t.obs = draw();
      t.next_obs = draw();
      t.action = static_cast<int>(rng() % kActions);
      t.reward = static_cast<double>(i % 7) / 7.0;
      t.terminal = i % 11 == 0;
      learner->Add(t);
    }
  };
  auto posteriors = [&](int threads) {
    QLearnerConfig c = ChainConfig();
    c.replay_capacity = 10000;
    c.refit_threads = threads;
    math::Rng init(5);
    QLearner learner(kObs, kActions, c, init);
    fill(&learner);
    math::Rng rng(9);
    learner.Train(20, rng);
    return learner.Publish().posteriors;
  };
  const std::vector<math::BayesLinRegState> one = posteriors(1);
  ASSERT_EQ(one.size(), static_cast<std::size_t>(kActions));
  for (int threads : {2, 3, 8}) {
    const std::vector<math::BayesLinRegState> many = posteriors(threads);
    ASSERT_EQ(many.size(), one.size());
    for (std::size_t a = 0; a < one.size(); ++a) {
      EXPECT_GT(one[a].count, 1024) << "action " << a;
      EXPECT_EQ(many[a].count, one[a].count) << threads << " threads, action " << a;
      EXPECT_EQ(many[a].yy, one[a].yy) << threads << " threads, action " << a;
      EXPECT_TRUE(many[a].phi_y == one[a].phi_y) << threads << " threads, action " << a;
      EXPECT_TRUE(many[a].precision_cholesky == one[a].precision_cholesky)
          << threads << " threads, action " << a;
    }
  }
  QLearnerConfig bad = ChainConfig();
  bad.refit_threads = 0;
  math::Rng init(1);
  EXPECT_THROW(QLearner(kObs, kActions, bad, init), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::learning
