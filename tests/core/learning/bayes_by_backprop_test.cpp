#include "core/learning/bayes_by_backprop.hpp"

#include <gtest/gtest.h>

#include <random>

namespace swarm::core::learning {
namespace {

NetworkTrainingConfig SmallNetwork() {
  NetworkTrainingConfig c;
  c.hidden_sizes = {16};
  c.batch_size = 64;
  c.steps_per_retrain = 300;
  c.weight_decay = 0.0;
  return c;
}

// Sparse binary contexts; action 1 pays 2 x0 - x1, action 0 pays 0 (noise-free).
BanditHistory MakeData(int n, math::Rng& rng) {
  BanditHistory h(8, 2);
  std::bernoulli_distribution on(0.4);
  for (int t = 0; t < n; ++t) {
    Eigen::VectorXf x(8);
    for (int i = 0; i < 8; ++i) x[i] = on(rng) ? 1.0f : 0.0f;
    h.Append(x, t % 2, t % 2 == 1 ? 2.0 * x[0] - x[1] : 0.0);
  }
  return h;
}

double MeanNetError(const BayesByBackpropNet& net, const BanditHistory& h) {
  math::MlpWorkspace<float> ws;
  net.MeanNet().Forward(h.Contexts(), &ws);
  double sse = 0.0;
  for (int i = 0; i < h.Size(); ++i) {
    const double e = ws.Output()(h.Action(i), i) - h.Reward(i);
    sse += e * e;
  }
  return sse / h.Size();
}

TEST(BayesByBackprop, ElboTrainingFitsTheMeanAndKeepsSigmaPositive) {
  math::Rng init(1), rng(2), data_rng(3);
  const BanditHistory h = MakeData(400, data_rng);
  BayesByBackpropNet net(8, 2, SmallNetwork(), {1.0, 0.01, 0.1}, init);
  const double before = MeanNetError(net, h);
  EXPECT_NEAR(net.Sigma().mean(), 0.01, 1e-6);
  const TrainStats stats = net.Train(h, rng);
  EXPECT_EQ(stats.nonfinite_steps, 0);
  const double after = MeanNetError(net, h);
  EXPECT_LT(after, 0.2 * before);
  EXPECT_TRUE((net.Sigma().array() > 0.0f).all());
  EXPECT_TRUE(net.Sigma().allFinite());
}

TEST(BayesByBackprop, DrawsSpreadAroundTheMean) {
  math::Rng init(4), rng(5);
  BayesByBackpropNet net(8, 2, SmallNetwork(), {1.0, 0.05, 1.0}, init);
  math::Mlp<float> draw(net.MeanNet().LayerSizes());
  const int n = 400;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(net.MeanNet().NumParams());
  Eigen::VectorXd sum_sq = sum;
  for (int k = 0; k < n; ++k) {
    net.SampleInto(rng, &draw);
    const Eigen::VectorXd d = (draw.Params() - net.MeanNet().Params()).cast<double>();
    sum += d;
    sum_sq += d.cwiseProduct(d);
  }
  // Per-parameter deviations are N(0, 0.05^2): pooled mean ~0, pooled variance ~0.0025.
  const double p = static_cast<double>(sum.size()) * n;
  EXPECT_NEAR(sum.sum() / p, 0.0, 5 * 0.05 / std::sqrt(p));
  EXPECT_NEAR(sum_sq.sum() / p, 0.0025, 0.0025 * 0.05);
}

TEST(BayesByBackprop, RejectsBadConfig) {
  math::Rng init(1);
  EXPECT_THROW(BayesByBackpropNet(8, 2, SmallNetwork(), {0.0, 0.01, 1.0}, init),
               std::invalid_argument);
  EXPECT_THROW(BayesByBackpropNet(8, 2, SmallNetwork(), {1.0, -1.0, 1.0}, init),
               std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::learning
