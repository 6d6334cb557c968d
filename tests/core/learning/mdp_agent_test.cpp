// MdpAgent's two halves see the same data: the actor absorbs exactly the n-step transitions the
// learner stores (in Observe and in EndEpisode's flush), so before any training its rank-one
// posteriors are a refit of the learner's replay on the same network.
#include "core/learning/mdp_agent.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/learning/n_step.hpp"
#include "core/learning/q_learner.hpp"
#include "tests/core/learning/n_step_agreement.hpp"

namespace swarm::core::learning {
namespace {

TEST(MdpAgentTest, TheActorAbsorbsTheNStepTransitionsTheLearnerStores) {
  MdpAgentConfig c;
  c.learner.network.hidden_sizes = {8, 8};
  c.learner.network.support = {11, -1.0, 1.0};
  c.learner.discount = 0.5;
  c.exploration = MdpGreedy{};
  c.n_step = 3;
  c.learning_starts = 1000;  // no training and no publication in this stream
  c.target_update_interval = 1000;
  math::Rng init(9);
  MdpAgent agent(2, 2, c, init);
  // The same network (the agent draws its learner first), fed the n-step windows by hand.
  math::Rng same_init(9);
  QLearner reference(2, 2, c.learner, same_init);
  NStepAccumulator n_step(c.n_step, c.learner.discount);
  std::vector<Transition> ready;

  math::Rng rng(1);
  const std::vector<Transition> stream = HandWorkedStream();
  for (std::size_t i = 0; i < stream.size(); ++i) {
    agent.Observe(stream[i], rng);
    n_step.Push(stream[i], &ready);
    if (i == 3 || i + 1 == stream.size()) {  // the terminal step, then the truncated end
      agent.EndEpisode();
      n_step.Flush(&ready);
    }
  }
  ASSERT_EQ(ready.size(), 6u);
  for (const Transition& t : ready) reference.Add(t);
  EXPECT_EQ(agent.Learner().Replay().TotalAdded(), 6);
  EXPECT_EQ(agent.Actor().LocalUpdates(), 6);
  EXPECT_EQ(agent.Actor().Version(), 0u);
  ExpectRankOneIsTheRefit(agent.Actor().Posteriors(), reference.Publish(), 1e-9);
}

}  // namespace
}  // namespace swarm::core::learning
