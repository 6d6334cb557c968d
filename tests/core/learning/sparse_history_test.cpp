// The sparse binary input path of the bandit trainer: BanditHistory's active indices and their
// switch-off, and RewardNetwork on a one-hot history against the dense computation.

#include <gtest/gtest.h>

#include <random>

#include "core/learning/bandit_history.hpp"
#include "core/learning/reward_network.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {
namespace {

// Mushroom-like one-hot context: `groups` attributes over `dim` rows, one 1 per attribute.
Eigen::VectorXf OneHotContext(int dim, int groups, math::Rng& rng) {
  Eigen::VectorXf x = Eigen::VectorXf::Zero(dim);
  for (int g = 0; g < groups; ++g) {
    x(std::uniform_int_distribution<int>(g * dim / groups, (g + 1) * dim / groups - 1)(rng)) = 1;
  }
  return x;
}

TEST(SparseHistory, StoresActiveIndicesOfOneHotContexts) {
  math::Rng rng(1);
  BanditHistory history(40, 2);
  EXPECT_TRUE(history.IsSparseBinary());
  for (int t = 0; t < 100; ++t) history.Append(OneHotContext(40, 8, rng), t % 2, 0.5);
  ASSERT_TRUE(history.IsSparseBinary());
  ASSERT_EQ(history.NumActive(), 8);
  ASSERT_EQ(history.ActiveInputs().cols(), 100);
  EXPECT_TRUE(UseSparseInputPath(history));
  for (int i = 0; i < history.Size(); ++i) {
    Eigen::VectorXf rebuilt = Eigen::VectorXf::Zero(40);
    for (int k = 0; k < 8; ++k) rebuilt(history.ActiveInputs()(k, i)) += 1.0f;
    EXPECT_EQ(rebuilt, history.Context(i)) << "observation " << i;
  }
}

TEST(SparseHistory, SwitchesOffOnNonBinaryOrDifferentCount) {
  math::Rng rng(2);
  BanditHistory non_binary(40, 2);
  non_binary.Append(OneHotContext(40, 8, rng), 0, 1.0);
  Eigen::VectorXf x = OneHotContext(40, 8, rng);
  x(0) = 0.5f;
  non_binary.Append(x, 1, 1.0);
  EXPECT_FALSE(non_binary.IsSparseBinary());
  EXPECT_FALSE(UseSparseInputPath(non_binary));
  non_binary.Append(OneHotContext(40, 8, rng), 0, 1.0);  // stays off
  EXPECT_FALSE(non_binary.IsSparseBinary());
  EXPECT_EQ(non_binary.ActiveInputs().cols(), 0);

  BanditHistory other_count(40, 2);
  other_count.Append(OneHotContext(40, 8, rng), 0, 1.0);
  other_count.Append(OneHotContext(40, 4, rng), 0, 1.0);
  EXPECT_FALSE(other_count.IsSparseBinary());

  // Binary but dense (half the inputs active): the dense GEMM path is kept.
  BanditHistory dense_binary(40, 2);
  dense_binary.Append(OneHotContext(40, 20, rng), 0, 1.0);
  EXPECT_TRUE(dense_binary.IsSparseBinary());
  EXPECT_FALSE(UseSparseInputPath(dense_binary));
}

// ForwardHistory (sparse) against Forward on the dense contexts, before and after a retrain
// that itself ran on the sparse path; and the retrain does fit the data.
TEST(SparseHistory, RewardNetworkSparsePathMatchesDense) {
  math::Rng rng(3);
  BanditHistory history(117, 2);
  for (int t = 0; t < 600; ++t) {
    const Eigen::VectorXf x = OneHotContext(117, 22, rng);
    const int a = t % 2;
    history.Append(x, a, a == 1 ? 2.0 * x(0) - 1.0 : 0.0);  // eat pays +1 iff input 0 is set
  }
  ASSERT_TRUE(UseSparseInputPath(history));
  math::Rng init(4);
  NetworkTrainingConfig config;
  config.steps_per_retrain = 200;
  RewardNetwork net(117, 2, config, init);
  for (int round = 0; round < 2; ++round) {
    math::MlpWorkspace<float> sparse_ws;
    math::MlpWorkspace<float> dense_ws;
    net.ForwardHistory(history, &sparse_ws);
    net.Forward(history.Contexts(), &dense_ws);
    EXPECT_LT((sparse_ws.Features() - dense_ws.Features()).cwiseAbs().maxCoeff(), 1e-5f);
    EXPECT_LT((sparse_ws.Output() - dense_ws.Output()).cwiseAbs().maxCoeff(), 1e-5f);
    if (round == 0) {
      const TrainStats stats = net.Train(history, {}, rng);
      EXPECT_EQ(stats.nonfinite_steps, 0);
      EXPECT_LT(stats.last_loss, 0.2);  // targets have variance ~0.5 (half the samples are 0)
    }
  }
}

}  // namespace
}  // namespace swarm::core::learning
