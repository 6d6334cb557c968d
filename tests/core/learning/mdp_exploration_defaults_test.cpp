// The MDP exploration defaults explore (issue 19): each test here fails with the bandit's
// settings put back (p = 2, lambda = 0.1, noise-scaled zeta^2; BNL-TS drawing once per episode).
#include <gtest/gtest.h>

#include <set>

#include "core/learning/ids.hpp"
#include "core/learning/mdp_agent.hpp"
#include "core/learning/mdp_exploration.hpp"
#include "core/learning/q_actor.hpp"
#include "core/learning/q_learner.hpp"

namespace swarm::core::learning {
namespace {

// Version 0 of an untrained learner (prior posteriors): 2 inputs, `actions` actions, two hidden
// layers of 8, 11 atoms on [-1, 1].
QPolicySnapshot UntrainedModel(int actions, std::uint64_t seed) {
  QLearnerConfig c;
  c.network.hidden_sizes = {8, 8};
  c.network.support = {11, -1.0, 1.0};
  math::Rng init(seed);
  return QLearner(2, actions, c, init).Latest();
}

// A known action, slightly better, against an untried one that is far more uncertain. With the
// defaults (p = 1, lambda = 0.1) and rho^2 = 0.25 (the Eq. 12 floor):
//   u = (1.0 + 0.001, 0.9 + 0.1) = (1.001, 1.0), l = (0.999, 0.8)
//   Delta = (1.001 - 0.999, 1.001 - 0.8) = (0.002, 0.201)
//   I = (log(1 + 1e-4 / 0.25) + 1e-5, log(1 + 1 / 0.25) + 1e-5) = (4.0992e-4, 1.60945)
//   ratio = (4.879, 0.12489): the untried action.
// With p = 2 (the bandit's exponent) the known action's ratio is (0.002)^2 / 4.0992e-4 = 0.00976
// against (0.201)^2 / 1.60945 = 0.0251 for the untried one: greedy.
TEST(MdpExplorationDefaultsTest, IdsTriesTheUncertainActionOverASlightlyBetterKnownOne) {
  const MdpInformationDirected rule;
  const Eigen::Vector2d mean(1.0, 0.9);
  const Eigen::Vector2d zeta2(1e-4, 1.0);
  const Eigen::Vector2d rho2(0.25, 0.25);
  double ratio = 0.0;
  EXPECT_EQ(IdsDecide(rule.ids, mean, zeta2, rho2, &ratio), 1);
  EXPECT_NEAR(ratio, 0.201 / (std::log(5.0) + 1e-5), 1e-12);
}

// The epistemic variance of an action whose posterior has seen many zero targets (sparse
// rewards) must not collapse with the posterior's noise estimate b/(a-1): the default is Eq. 7's
// phi' Lambda^-1 phi. Action 1 is untried; action 0 has 2000 observations of 0 at this state.
// IDS must try action 1.
TEST(MdpExplorationDefaultsTest, IdsEpistemicVarianceIgnoresTheCollapsedNoiseEstimate) {
  QPolicySnapshot model = UntrainedModel(2, 7);
  const Eigen::Vector2f x(0.3f, -0.2f);
  DistributionalQNetwork net(model.network, 2, model.support);
  QForward f;
  net.Forward(x, &f);
  math::BayesLinReg known(model.prior);
  for (int i = 0; i < 2000; ++i) known.Update(f.Features().col(0).cast<double>(), 0.0);
  ASSERT_LT(known.NoiseVariance(), 0.01);  // b/(a-1) has collapsed
  model.posteriors[0] = known.State();
  QActor ids(MdpInformationDirected{});
  ids.Install(model);
  math::Rng rng(1);
  EXPECT_EQ(ids.Act(x, rng), 1);
  EXPECT_GT(ids.LastDecision().zeta2[1], 100.0 * ids.LastDecision().zeta2[0]);
}

// BNL-TS = BDQN with a fresh draw every few decisions by default (T = 4): at one state of an
// untrained model (prior posteriors), the decisions of one episode differ.
TEST(MdpExplorationDefaultsTest, ThompsonDecisionsVaryWithinAnEpisode) {
  QActor ts(MdpThompson{});
  ts.Install(UntrainedModel(4, 3));
  math::Rng rng(5);
  ts.StartEpisode(rng);
  const Eigen::Vector2f x(0.5f, 0.1f);
  std::set<int> chosen;
  for (int i = 0; i < 50; ++i) chosen.insert(ts.Act(x, rng));
  EXPECT_GE(chosen.size(), 2u);
}

// A chain of kLength cells, start at cell 0, reward 1 only on entering the last cell (terminal).
// Four actions, and which one moves right is drawn per cell (DeepSea's trick, Osband et al.
// 2019), so no constant action walks the chain; of the other three, one moves left and two do
// nothing (DoorKey's no-op actions). Observation: the one-hot cell. A uniformly random policy
// reaches the end within the horizon in about 1.8 % of episodes (simulated).
class Chain {
 public:
  static constexpr int kLength = 8;
  static constexpr int kHorizon = 2 * kLength;
  static constexpr int kActions = 4;

  explicit Chain(math::Rng& layout_rng) {
    for (int& a : right_) a = std::uniform_int_distribution<int>(0, kActions - 1)(layout_rng);
    for (int i = 0; i < kLength; ++i) left_[i] = (right_[i] + 1) % kActions;
  }
  Eigen::VectorXf Reset() {
    cell_ = 0;
    t_ = 0;
    return Obs();
  }
  // Returns the reward; *done is set at the end cell or the horizon, *terminal at the end cell.
  double Step(int action, bool* done, bool* terminal) {
    const int here = cell_;
    if (action == right_[here]) {
      ++cell_;
    } else if (action == left_[here] && here > 0) {
      --cell_;
    }
    ++t_;
    *terminal = cell_ == kLength - 1;
    *done = *terminal || t_ >= kHorizon;
    return *terminal ? 1.0 : 0.0;
  }
  Eigen::VectorXf Obs() const {
    Eigen::VectorXf x = Eigen::VectorXf::Zero(kLength);
    x[cell_] = 1.0f;
    return x;
  }

 private:
  std::array<int, kLength> right_{};
  std::array<int, kLength> left_{};
  int cell_{0};
  int t_{0};
};

// Episodes (of `episodes`) in which the agent with `exploration` reached the end of the chain.
int EpisodesReachingTheEnd(const MdpExploration& exploration, int episodes, std::uint64_t seed) {
  math::Rng layout(seed);
  Chain chain(layout);
  MdpAgentConfig c;
  c.learner.network.hidden_sizes = {32, 32};
  c.learner.network.support = {21, -0.5, 1.5};
  c.learner.lr = math::ExponentialDecayLr{1e-3, 1e-3, 1};
  c.learner.replay_capacity = 10000;
  c.learner.bayesian = true;
  c.exploration = exploration;
  c.learning_starts = 64;
  c.target_update_interval = 64;
  c.n_step = 3;
  math::Rng init(seed + 1);
  math::Rng act(seed + 2);
  math::Rng minibatch(seed + 3);
  MdpAgent agent(Chain::kLength, Chain::kActions, c, init);
  int reached = 0;
  Transition t;
  for (int e = 0; e < episodes; ++e) {
    Eigen::VectorXf obs = chain.Reset();
    agent.StartEpisode(act);
    bool done = false;
    while (!done) {
      t.obs = obs;
      t.action = agent.Act(obs, act);
      t.reward = chain.Step(t.action, &done, &t.terminal);
      t.next_obs = chain.Obs();
      agent.Observe(t, minibatch);
      obs = t.next_obs;
      reached += t.terminal ? 1 : 0;
    }
    agent.EndEpisode();
  }
  return reached;
}

TEST(MdpExplorationDefaultsTest, DefaultIdsReachesTheEndOfAChainThatGreedyNeverReaches) {
  constexpr int kEpisodes = 150;
  for (std::uint64_t seed : {11u, 12u}) {
    SCOPED_TRACE(seed);
    EXPECT_GT(EpisodesReachingTheEnd(MdpInformationDirected{}, kEpisodes, seed), 0);
    EXPECT_EQ(EpisodesReachingTheEnd(MdpGreedy{}, kEpisodes, seed), 0);
  }
}

TEST(MdpExplorationDefaultsTest, DefaultThompsonReachesTheEndOfTheChain) {
  EXPECT_GT(EpisodesReachingTheEnd(MdpThompson{}, 150, 11), 0);
}

}  // namespace
}  // namespace swarm::core::learning
