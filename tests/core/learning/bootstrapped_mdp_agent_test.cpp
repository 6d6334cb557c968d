// The bootstrapped MDP agents: the Bootstrapped IDS decision on hand-built ensembles, head
// sampling, the factory, and both agents learning a small chain MDP.
#include "core/learning/bootstrapped_mdp_agent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace swarm::core::learning {
namespace {

// Two actions, two heads. Action 0: both heads say 1 (mean 1, variance 0). Action 1: heads 0
// and 1.6 (mean 0.8, variance 0.64). Equal C51 variances, so the normalised return variance is
// 1 for both and Eq. 12 gives sigma2 = max(0.25, 1 - zeta2) = (1, 0.36).
struct HandCase {
  Eigen::MatrixXf values{{1.0f, 1.0f}, {0.0f, 1.6f}};
  Eigen::VectorXd distribution_variance{Eigen::VectorXd::Constant(2, 3.0)};
};

TEST(BootstrappedIdsDecide, TakesTheUncertainActionWhenTheRatioSaysSo) {
  // lambda = 1: u = (1, 1.6), l = (1, 0), Delta = (0.6, 1.6);
  // I = (log(1 + 0 / 1) + 1e-5, log(1 + 0.64 / 0.36) + 1e-5) = (1e-5, 1.0217);
  // Delta^2 / I = (36000, 2.505): IDS takes action 1, although the ensemble mean prefers 0.
  const HandCase h;
  MdpInformationDirected rule;
  rule.ids.lambda = 1.0;
  DecisionWorkspace ws;
  EXPECT_EQ(BootstrappedIdsDecide(rule, h.values, h.distribution_variance, &ws), 1);
  EXPECT_NEAR(ws.mean[0], 1.0, 1e-7);
  EXPECT_NEAR(ws.mean[1], 0.8, 1e-7);
  EXPECT_NEAR(ws.zeta2[0], 0.0, 1e-12);
  EXPECT_NEAR(ws.zeta2[1], 0.64, 1e-6);
  EXPECT_NEAR(ws.sigma2[0], 1.0, 1e-12);
  EXPECT_NEAR(ws.sigma2[1], 0.36, 1e-6);
}

TEST(BootstrappedIdsDecide, TakesTheSafeActionWhenItsRegretBoundIsZero) {
  // lambda = 0.1: u = (1, 0.88), l = (1, 0.72): Delta = (0, 0.28), so action 0's ratio is 0.
  const HandCase h;
  MdpInformationDirected rule;
  rule.ids.lambda = 0.1;
  DecisionWorkspace ws;
  EXPECT_EQ(BootstrappedIdsDecide(rule, h.values, h.distribution_variance, &ws), 0);
}

TEST(BootstrappedIdsDecide, TheFloorOfEq12BoundsTheInformationOfALargeDisagreement) {
  // Action 0: both heads 0.5. Action 1: heads -1 and 3 (mean 1, zeta2 = 4, more than the
  // normalised return variance 1), so Eq. 12 floors sigma2_1 at 0.25 and I_1 = log(1 + 16).
  // lambda = 0.5: u = (0.5, 2), l = (0.5, 0), Delta = (1.5, 2);
  // Delta^2 / I = (2.25 / 1e-5, 4 / 2.833 = 1.41): action 1.
  const Eigen::MatrixXf values{{0.5f, 0.5f}, {-1.0f, 3.0f}};
  MdpInformationDirected rule;
  rule.ids.lambda = 0.5;
  DecisionWorkspace ws;
  EXPECT_EQ(BootstrappedIdsDecide(rule, values, Eigen::VectorXd::Ones(2), &ws), 1);
  EXPECT_NEAR(ws.zeta2[1], 4.0, 1e-9);
  EXPECT_DOUBLE_EQ(ws.sigma2[1], 0.25);
  EXPECT_THROW(BootstrappedIdsDecide(rule, values, Eigen::VectorXd::Ones(3), &ws),
               std::invalid_argument);
}

// The chain of q_learner_test: kStates one-hot states; action 0 moves right and from the last
// state ends the episode with reward 1; action 1 ends it at once with reward `quit_reward`
// (0.2 there). Q*(s, 0) = 0.9^(kStates - 1 - s) >= 0.729, Q*(s, 1) = quit_reward, so moving
// right is optimal everywhere.
constexpr int kStates = 4;
constexpr double kGamma = 0.9;

Eigen::VectorXf OneHot(int s) {
  Eigen::VectorXf x = Eigen::VectorXf::Zero(kStates);
  x[s] = 1.0f;
  return x;
}

BootstrappedMdpAgentConfig ChainConfig(MdpAlgorithm algorithm) {
  BootstrappedMdpAgentConfig c;
  c.learner.network.hidden_sizes = {32, 32};
  c.learner.network.support = {51, -0.5, 1.5};
  c.learner.discount = kGamma;
  c.learner.replay_capacity = 5000;
  c.learner.lr = math::ConstantLr{1e-3};
  c.learning_starts = 100;
  c.target_update_interval = 100;
  return MakeBootstrappedMdpAgentConfig(algorithm, c);
}

// Trains on episodes of the chain for `steps` steps; returns the agent.
BootstrappedMdpAgent TrainOnChain(MdpAlgorithm algorithm, double quit_reward, int steps,
                                  std::uint64_t seed) {
  math::Rng init(seed);
  math::Rng act_rng(seed + 1);
  math::Rng train_rng(seed + 2);
  BootstrappedMdpAgent agent(kStates, 2, ChainConfig(algorithm), init);
  int s = 0;
  agent.StartEpisode(act_rng);
  Transition t;
  for (int step = 0; step < steps; ++step) {
    const int a = agent.Act(OneHot(s), act_rng);
    t.obs = OneHot(s);
    t.action = a;
    t.terminal = a == 1 || s == kStates - 1;
    t.reward = a == 1 ? quit_reward : (s == kStates - 1 ? 1.0 : 0.0);
    t.next_obs = OneHot(t.terminal ? s : s + 1);
    agent.Observe(t, train_rng);
    if (t.terminal) {
      agent.EndEpisode();
      s = 0;
      agent.StartEpisode(act_rng);
    } else {
      ++s;
    }
  }
  return agent;
}

// Whether the ensemble-greedy policy of the target network moves right in every state.
bool GreedyPolicyIsOptimal(const BootstrappedMdpAgent& agent) {
  BootstrappedForward f;
  DecisionWorkspace ws;
  for (int s = 0; s < kStates; ++s) {
    if (EnsembleGreedyAction(agent.Learner().Target(), OneHot(s), &f, &ws) != 0) return false;
  }
  return true;
}

TEST(BootstrappedMdpAgent, BootstrappedDqnLearnsTheChainAndItsValues) {
  // Quitting pays 0.2 at once, so a greedy learner that has not yet seen the far reward quits;
  // per-episode heads carry some episodes to the end (10 of 10 seeds tried).
  const BootstrappedMdpAgent agent = TrainOnChain(MdpAlgorithm::kBootDqn, 0.2, 3000, 11);
  EXPECT_TRUE(GreedyPolicyIsOptimal(agent));
  BootstrappedForward f;
  DecisionWorkspace ws;
  for (int s = 0; s < kStates; ++s) {
    EnsembleGreedyAction(agent.Learner().Target(), OneHot(s), &f, &ws);
    EXPECT_NEAR(ws.mean[0], std::pow(kGamma, kStates - 1 - s), 0.1) << "state " << s;
  }
}

TEST(BootstrappedMdpAgent, BootstrappedIdsLearnsTheChainInMostSeeds) {
  // Quitting costs 0.5 here: 5 of these 5 seeds. IDS with lambda = 0.1 explores less than
  // Bootstrapped DQN on this chain: with a 0.2 quitting reward it found the far reward in 5 of
  // 10 seeds (Bootstrapped DQN 10 of 10), with -0.2 in 8 of 10. Once every head agrees on the
  // quitting value its regret bound is ~0 and IDS keeps taking it. Values of actions IDS stops
  // taking stay wherever the heads left them, so only the greedy policy is checked.
  int solved = 0;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    solved +=
        GreedyPolicyIsOptimal(TrainOnChain(MdpAlgorithm::kBootIds, -0.5, 4000, 100 + 7 * seed));
  }
  EXPECT_GE(solved, 4) << solved;
}

TEST(BootstrappedMdpAgent, BootstrappedDqnDrawsItsHeadPerEpisode) {
  math::Rng init(1);
  BootstrappedMdpAgent agent(kStates, 2, ChainConfig(MdpAlgorithm::kBootDqn), init);
  math::Rng rng(2);
  std::set<int> heads;
  for (int episode = 0; episode < 200; ++episode) {
    agent.StartEpisode(rng);
    heads.insert(agent.ActingHead());
    // Within an episode the decision is the acting head's greedy action.
    const int a = agent.Act(OneHot(0), rng);
    BootstrappedForward f;
    agent.Learner().Online().Forward(OneHot(0), &f);
    Eigen::Index best = 0;
    f.HeadValues(agent.ActingHead(), 0).maxCoeff(&best);
    EXPECT_EQ(a, static_cast<int>(best));
  }
  EXPECT_EQ(heads.size(), 10u);  // K = 10 by default, all drawn
}

TEST(BootstrappedMdpAgent, TheFactoryConfiguresTheVariantsAndRejectsOthers) {
  const BootstrappedMdpAgentConfig dqn = ChainConfig(MdpAlgorithm::kBootDqn);
  EXPECT_TRUE(std::holds_alternative<BootstrappedHeadSample>(dqn.exploration));
  EXPECT_FALSE(dqn.learner.network.distributional_head);
  const BootstrappedMdpAgentConfig ids = ChainConfig(MdpAlgorithm::kBootIds);
  EXPECT_TRUE(std::holds_alternative<MdpInformationDirected>(ids.exploration));
  EXPECT_TRUE(ids.learner.network.distributional_head);
  EXPECT_THROW(MakeBootstrappedMdpAgentConfig(MdpAlgorithm::kBnlIds, dqn), std::invalid_argument);
  EXPECT_THROW(MakeMdpAgentConfig(MdpAlgorithm::kBootIds, MdpAgentConfig{}), std::invalid_argument);
  BootstrappedMdpAgentConfig no_c51 = ids;
  no_c51.learner.network.distributional_head = false;
  EXPECT_THROW(Validate(no_c51), std::invalid_argument);
  EXPECT_EQ(ParseMdpAlgorithm("boot-ids"), MdpAlgorithm::kBootIds);
  EXPECT_EQ(MdpAlgorithmName(MdpAlgorithm::kBootDqn), "boot-dqn");
  EXPECT_TRUE(IsBootstrapped(MdpAlgorithm::kBootDqn));
  EXPECT_FALSE(IsBootstrapped(MdpAlgorithm::kDqn));
}

}  // namespace
}  // namespace swarm::core::learning
