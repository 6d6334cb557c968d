// The bootstrapped learner: a head learns only from the transitions its mask includes, with the
// mask weight as multiplicity.
#include "core/learning/bootstrapped_q_learner.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swarm::core::learning {
namespace {

constexpr int kObs = 2;
constexpr int kActions = 2;

BootstrappedQLearnerConfig TestConfig(int heads) {
  BootstrappedQLearnerConfig c;
  c.network.hidden_sizes = {16, 16};
  c.bootstrap.num_models = heads;
  c.discount = 0.9;
  c.replay_capacity = 1000;
  c.lr = math::ExponentialDecayLr{3e-3, 3e-5, 1500};
  c.huber_delta = 10.0;  // quadratic over the test's errors: the fixed point is a weighted mean
  return c;
}

// A terminal transition from the one state with action 0 and the given reward.
Transition Terminal(double reward) {
  Transition t;
  t.obs = Eigen::VectorXf::Ones(kObs);
  t.next_obs = t.obs;
  t.action = 0;
  t.reward = reward;
  t.terminal = true;
  return t;
}

Eigen::VectorXf Mask(std::initializer_list<float> w) {
  Eigen::VectorXf m(static_cast<Eigen::Index>(w.size()));
  Eigen::Index i = 0;
  for (float v : w) m[i++] = v;
  return m;
}

double HeadValue(const BootstrappedQLearner& learner, int k) {
  BootstrappedForward f;
  learner.Online().Forward(Eigen::VectorXf::Ones(kObs), &f);
  return f.HeadValues(k, 0)[0];
}

TEST(BootstrappedQLearner, AHeadWhoseMaskExcludesEveryTransitionNeverMoves) {
  math::Rng init(1);
  BootstrappedQLearner learner(kObs, kActions, TestConfig(3), init);
  for (int i = 0; i < 50; ++i) {
    learner.Add(Terminal(i % 2 == 0 ? 1.0 : -0.5), Mask({0.0f, 1.0f, i % 3 == 0 ? 2.0f : 1.0f}));
  }
  const BootstrappedQNetwork before = learner.Online();
  math::Rng rng(2);
  const QTrainStats stats = learner.Train(100, rng);
  EXPECT_EQ(stats.steps, 100);
  const BootstrappedQNetwork& after = learner.Online();
  const int head0 = BootstrappedQNetwork::HeadPart(0);
  EXPECT_EQ(after.Part(head0).Params(), before.Part(head0).Params());
  for (int part : {0, BootstrappedQNetwork::HeadPart(1), BootstrappedQNetwork::HeadPart(2)}) {
    EXPECT_NE(after.Part(part).Params(), before.Part(part).Params()) << "part " << part;
  }
  // The target moves only when synced.
  EXPECT_EQ(learner.Target().Part(0).Params(), before.Part(0).Params());
  learner.SyncTarget();
  EXPECT_EQ(learner.Target().Part(0).Params(), after.Part(0).Params());
}

TEST(BootstrappedQLearner, EachHeadFitsItsOwnWeightedResample) {
  // Rewards +1 and -1 for the same state and action. Head 0 sees only the +1 data, head 1 only
  // the -1 data, head 2 sees +1 three times for every -1 (Poisson-like weights): its
  // squared-loss fixed point is (3 * 1 + 1 * (-1)) / 4 = 0.5.
  math::Rng init(3);
  BootstrappedQLearner learner(kObs, kActions, TestConfig(3), init);
  for (int i = 0; i < 64; ++i) {
    learner.Add(Terminal(1.0), Mask({1.0f, 0.0f, 3.0f}));
    learner.Add(Terminal(-1.0), Mask({0.0f, 1.0f, 1.0f}));
  }
  math::Rng rng(4);
  learner.Train(1500, rng);
  EXPECT_NEAR(HeadValue(learner, 0), 1.0, 0.1);
  EXPECT_NEAR(HeadValue(learner, 1), -1.0, 0.1);
  EXPECT_NEAR(HeadValue(learner, 2), 0.5, 0.1);
}

TEST(BootstrappedQLearner, NonTerminalTargetsBootstrapFromTheHeadsOwnTarget) {
  // x -> x with reward 0.1, not terminal, every head: Q = 0.1 / (1 - 0.9) = 1 once the target
  // is synced often enough.
  math::Rng init(5);
  BootstrappedQLearnerConfig c = TestConfig(2);
  c.lr = math::ConstantLr{3e-3};
  BootstrappedQLearner learner(kObs, kActions, c, init);
  Transition t = Terminal(0.1);
  t.terminal = false;
  for (int i = 0; i < 32; ++i) learner.Add(t, Mask({1.0f, 1.0f}));
  math::Rng rng(6);
  for (int round = 0; round < 60; ++round) {
    learner.Train(50, rng);
    learner.SyncTarget();
  }
  EXPECT_NEAR(HeadValue(learner, 0), 1.0, 0.1);
  EXPECT_NEAR(HeadValue(learner, 1), 1.0, 0.1);
}

TEST(BootstrappedQLearner, DrawsAMaskPerTransitionAndRejectsBadInput) {
  math::Rng init(7);
  BootstrappedQLearner learner(kObs, kActions, TestConfig(4), init);
  math::Rng mask_rng(8);
  learner.Add(Terminal(0.0), mask_rng);
  ASSERT_EQ(learner.Replay().Size(), 1);
  EXPECT_EQ(learner.Mask(learner.Replay().SlotOfAge(0)).size(), 4);
  EXPECT_THROW(learner.Add(Terminal(0.0), Mask({1.0f, 1.0f})), std::invalid_argument);
  EXPECT_THROW(learner.Add(Terminal(0.0), Mask({1.0f, -1.0f, 1.0f, 1.0f})), std::invalid_argument);
  Transition bad = Terminal(0.0);
  bad.action = kActions;
  EXPECT_THROW(learner.Add(bad, mask_rng), std::invalid_argument);
  EXPECT_EQ(learner.Replay().Size(), 1);
  BootstrappedQLearnerConfig c = TestConfig(4);
  c.huber_delta = 0.0;
  math::Rng again(7);
  EXPECT_THROW(BootstrappedQLearner(kObs, kActions, c, again), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::learning
