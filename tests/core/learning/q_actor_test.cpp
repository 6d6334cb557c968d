// QActor::LastZeta2: the epistemic variance of a chosen action is the same whatever rule chose
// it (IDS computes it for every action, greedy on demand), and there is none without posteriors.
#include "core/learning/q_actor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/learning/q_learner.hpp"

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

}  // namespace
}  // namespace swarm::core::learning
