// QActor::LastZeta2: the epistemic variance of a chosen action is the same whatever rule chose
// it (IDS computes it for every action, greedy on demand), and there is none without posteriors.
// QActor::UpdatePosterior: on the n-step transitions the learner stores, the rank-one posteriors
// are the learner's refit.
#include "core/learning/q_actor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/learning/n_step.hpp"
#include "core/learning/q_learner.hpp"
#include "tests/core/learning/n_step_agreement.hpp"

namespace swarm::core::learning {
namespace {

TEST(QActorTest, LastZeta2IsTheRulesOwnOrComputedOnDemand) {
  QLearnerConfig c;
  c.network.hidden_sizes = {8, 8};
  c.network.support = {11, -1.0, 1.0};
  math::Rng init(4);
  QLearner learner(2, 3, c, init);
  QPolicySnapshot model = learner.Latest();
  // Action 0's posterior has seen this state's features often: less uncertain than the others.
  const Eigen::Vector2f x(0.3f, -0.2f);
  DistributionalQNetwork net(model.network, 3, model.support);
  QForward f;
  net.Forward(x, &f);
  math::BayesLinReg known(model.prior);
  for (int i = 0; i < 50; ++i) known.Update(f.Features().col(0).cast<double>(), 0.1);
  model.posteriors[0] = known.State();

  math::Rng rng(1);
  QActor ids(MdpInformationDirected{});
  ids.Install(model);
  ids.Act(x, rng);
  QActor greedy(MdpGreedy{});
  greedy.Install(model);
  greedy.Act(x, rng);
  for (int a = 0; a < 3; ++a) {
    EXPECT_GT(greedy.LastZeta2(a), 0.0);
    EXPECT_NEAR(greedy.LastZeta2(a), ids.LastDecision().zeta2[a],
                1e-12 * ids.LastDecision().zeta2[a]);
    EXPECT_EQ(ids.LastZeta2(a), ids.LastDecision().zeta2[a]);
  }
  EXPECT_LT(greedy.LastZeta2(0), greedy.LastZeta2(1));
  EXPECT_THROW(greedy.LastZeta2(3), std::out_of_range);

  QPolicySnapshot bare = model;
  bare.posteriors.clear();
  QActor dqn(MdpGreedy{});
  EXPECT_TRUE(std::isnan(dqn.LastZeta2(0)));  // no model yet
  dqn.Install(bare);
  dqn.Act(x, rng);
  EXPECT_TRUE(std::isnan(dqn.LastZeta2(0)));
}

// Install's strong guarantee (issue 21): a model whose posterior state is invalid (a zero
// Cholesky diagonal, which only SetState rejects) or that lacks the posteriors the rule needs is
// refused, and the model installed before keeps acting exactly as before.
TEST(QActorTest, AFailedInstallLeavesTheOldModelInPlace) {
  QLearnerConfig c;
  c.network.hidden_sizes = {8, 8};
  c.network.support = {11, -1.0, 1.0};
  math::Rng init(4);
  QLearner learner(2, 3, c, init);
  const QPolicySnapshot good = learner.Latest();
  QActor actor(MdpInformationDirected{});
  actor.Install(good);
  const Eigen::Vector2f x(0.3f, -0.2f);
  math::Rng rng_a(9);
  const int before = actor.Act(x, rng_a);
  const ActDiagnostics decision = actor.LastDecision();

  QPolicySnapshot zero_diagonal = good;
  zero_diagonal.version = 5;
  zero_diagonal.network.values[0] += 1.0f;  // another network: it must not be installed
  zero_diagonal.posteriors[2].precision_cholesky(1, 1) = 0.0;
  EXPECT_THROW(actor.Install(zero_diagonal), std::invalid_argument);
  QPolicySnapshot bare = zero_diagonal;
  bare.posteriors.clear();
  EXPECT_THROW(actor.Install(bare), std::invalid_argument);

  EXPECT_EQ(actor.Version(), good.version);
  ASSERT_EQ(actor.Posteriors().size(), 3u);
  math::Rng rng_b(9);
  EXPECT_EQ(actor.Act(x, rng_b), before);
  EXPECT_EQ(actor.LastDecision().value, decision.value);
  EXPECT_EQ(actor.LastDecision().zeta2, decision.zeta2);
}

// Validate compares the network's output with num_actions x atoms in 64 bits: values whose int
// product overflows are refused, not undefined behaviour (a checkpoint file is untrusted too;
// before, UBSan flagged the wrapped product).
TEST(QPolicySnapshotTest, OutputSizeNearTwoToTheThirtyOneIsRefusedWithoutOverflow) {
  QLearnerConfig c;
  c.network.hidden_sizes = {4};
  c.network.support = {11, -1.0, 1.0};
  math::Rng init(1);
  QPolicySnapshot s = QLearner(2, 3, c, init).Latest();
  s.num_actions = 1 << 29;
  s.support.atoms = 16;  // 2^33: wraps in int
  EXPECT_THROW(Validate(s), std::invalid_argument);
}

// n = 3, gamma = 0.5 on a hand-worked stream: an episode of four steps ending in a terminal one,
// then one truncated after two. The actor holds the learner's version 0 (prior posteriors) and
// absorbs the n-step transitions by rank-one updates; the learner stores the same ones and
// publishes without training (theta^- = theta, the same network), so its refit must give the
// actor's posteriors.
TEST(QActorTest, RankOneUpdatesOnTheNStepTransitionsAreTheLearnersRefit) {
  constexpr double kGamma = 0.5;
  const std::vector<Transition> stream = HandWorkedStream();
  NStepAccumulator n_step(3, kGamma);
  std::vector<Transition> ready;
  for (const Transition& t : stream) n_step.Push(t, &ready);
  n_step.Flush(&ready);  // the truncated end

  // The windows by hand: start state, r_t + gamma r_t+1 + gamma^2 r_t+2, n, terminal, end state.
  struct Window {
    int start;
    double reward;
    int steps;
    bool terminal;
    int end;
  };
  const Window expected[] = {{0, 1.0 + 0.5 * 2.0 + 0.25 * 3.0, 3, false, 3},
                             {1, 2.0 + 0.5 * 3.0 + 0.25 * 4.0, 3, true, 4},
                             {2, 3.0 + 0.5 * 4.0, 2, true, 4},
                             {3, 4.0, 1, true, 4},
                             {5, 5.0 + 0.5 * 6.0, 2, false, 7},
                             {6, 6.0, 1, false, 7}};
  ASSERT_EQ(ready.size(), 6u);
  for (std::size_t i = 0; i < ready.size(); ++i) {
    const Window& w = expected[i];
    EXPECT_EQ(ready[i].obs, StreamState(w.start)) << "window " << i;
    EXPECT_DOUBLE_EQ(ready[i].reward, w.reward) << "window " << i;
    EXPECT_EQ(ready[i].steps, w.steps) << "window " << i;
    EXPECT_EQ(ready[i].terminal, w.terminal) << "window " << i;
    EXPECT_EQ(ready[i].next_obs, StreamState(w.end)) << "window " << i;
  }

  QLearnerConfig c;
  c.network.hidden_sizes = {8, 8};
  c.network.support = {11, -1.0, 1.0};
  c.discount = kGamma;
  math::Rng init(4);
  QLearner learner(2, 2, c, init);
  QActor actor(MdpGreedy{});
  actor.Install(learner.Latest());
  ASSERT_EQ(learner.Latest().version, 0u);
  for (const Transition& t : ready) {
    actor.UpdatePosterior(t);
    learner.Add(t);
  }
  EXPECT_EQ(actor.LocalUpdates(), 6);
  EXPECT_EQ(actor.Posteriors()[0].Count(), 3);
  EXPECT_EQ(actor.Posteriors()[1].Count(), 3);
  ExpectRankOneIsTheRefit(actor.Posteriors(), learner.Publish(), 1e-9);
}

}  // namespace
}  // namespace swarm::core::learning
