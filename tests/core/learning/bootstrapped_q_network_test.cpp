// The bootstrapped network: shapes, the backward pass against finite differences, and the
// ensemble statistics against a hand computation.
#include "core/learning/bootstrapped_q_network.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace swarm::core::learning {
namespace {

constexpr int kObs = 3;
constexpr int kActions = 2;
constexpr int kHeads = 3;

BootstrappedQNetworkConfig SmallConfig() {
  BootstrappedQNetworkConfig c;
  c.hidden_sizes = {8, 6};
  c.distributional_head = true;
  c.support = {5, -1.0, 1.0};
  return c;
}

TEST(BootstrappedQNetwork, HasOneTorsoKHeadsAndAC51HeadOfTheDocumentedShapes) {
  math::Rng init(1);
  const BootstrappedQNetwork net(kObs, kActions, kHeads, SmallConfig(), init);
  ASSERT_EQ(net.NumParts(), kHeads + 2);
  EXPECT_EQ(net.Part(0).LayerSizes(), (std::vector<int>{kObs, 8}));
  for (int k = 0; k < kHeads; ++k) {
    EXPECT_EQ(net.Part(BootstrappedQNetwork::HeadPart(k)).LayerSizes(),
              (std::vector<int>{8, 6, kActions}));
  }
  EXPECT_EQ(net.Part(kHeads + 1).LayerSizes(), (std::vector<int>{8, 6, kActions * 5}));
  BootstrappedForward f;
  net.Forward(Eigen::MatrixXf::Ones(kObs, 4), &f);
  ASSERT_EQ(f.heads.size(), static_cast<std::size_t>(kHeads));
  EXPECT_EQ(f.heads[0].Output().rows(), kActions);
  EXPECT_EQ(f.heads[0].Output().cols(), 4);
  EXPECT_TRUE((f.features.array() >= 0.0f).all());
  for (int a = 0; a < kActions; ++a) EXPECT_NEAR(net.Probs(f, a, 2).sum(), 1.0f, 1e-5f);
  // Heads start from different draws: they disagree.
  EXPECT_NE(f.HeadValues(0, 0), f.HeadValues(1, 0));
  math::Rng bad(1);
  BootstrappedQNetworkConfig one_layer = SmallConfig();
  one_layer.hidden_sizes = {8};
  EXPECT_THROW(BootstrappedQNetwork(kObs, kActions, kHeads, one_layer, bad), std::invalid_argument);
  EXPECT_THROW(BootstrappedQNetwork(kObs, kActions, 0, SmallConfig(), bad), std::invalid_argument);
}

// L = sum G .* Q (all heads stacked) + sum H .* logits: dL/dQ = G and dL/dlogits = H, so the
// backward pass must give the finite-difference slope of L in every part.
TEST(BootstrappedQNetwork, BackwardMatchesFiniteDifferencesInEveryPart) {
  math::Rng init(2);
  BootstrappedQNetwork net(kObs, kActions, kHeads, SmallConfig(), init);
  std::mt19937_64 rng(3);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  const int batch = 4;
  const auto draw = [&](int rows) {
    Eigen::MatrixXf m(rows, batch);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
    return m;
  };
  const Eigen::MatrixXf x = draw(kObs);
  const Eigen::MatrixXf g = draw(kHeads * kActions);
  const Eigen::MatrixXf h = draw(kActions * 5);
  const auto loss = [&](const BootstrappedQNetwork& n) {
    BootstrappedForward f;
    n.Forward(x, &f);
    double l = 0.0;
    for (int k = 0; k < kHeads; ++k) {
      l += (g.middleRows(k * kActions, kActions).array() * f.heads[k].Output().array())
               .cast<double>()
               .sum();
    }
    return l + (h.array() * f.distributional.Output().array()).cast<double>().sum();
  };
  BootstrappedForward f;
  net.Forward(x, &f);
  std::vector<Eigen::VectorXf> grads;
  net.Backward(x, g, h, &f, &grads);
  ASSERT_EQ(grads.size(), static_cast<std::size_t>(net.NumParts()));
  const float eps = 1e-2f;
  for (int part = 0; part < net.NumParts(); ++part) {
    ASSERT_EQ(grads[part].size(), net.Part(part).NumParams());
    for (Eigen::Index i = 0; i < net.Part(part).NumParams(); i += 5) {
      BootstrappedQNetwork plus = net;
      BootstrappedQNetwork minus = net;
      plus.MutablePart(part).MutableParams()[i] += eps;
      minus.MutablePart(part).MutableParams()[i] -= eps;
      const double numeric = (loss(plus) - loss(minus)) / (2.0 * eps);
      EXPECT_NEAR(grads[part][i], numeric, 2e-2 * (1.0 + std::abs(numeric)))
          << "part " << part << " parameter " << i;
    }
  }
  // The wrong gradient shape is refused.
  EXPECT_THROW(net.Backward(x, g.topRows(kActions), h, &f, &grads), std::invalid_argument);
}

TEST(EnsembleStatistics, MeanAndPopulationVarianceOverHeadsPerAction) {
  Eigen::MatrixXf values(2, 3);
  values << 1.0f, 2.0f, 3.0f,  // action 0: mean 2, variance (1 + 0 + 1) / 3
      0.0f, 0.0f, 6.0f;        // action 1: mean 2, variance (4 + 4 + 16) / 3
  Eigen::VectorXd mean, variance;
  EnsembleStatistics(values, &mean, &variance);
  EXPECT_DOUBLE_EQ(mean[0], 2.0);
  EXPECT_DOUBLE_EQ(mean[1], 2.0);
  EXPECT_NEAR(variance[0], 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(variance[1], 8.0, 1e-12);
  // One head: no disagreement.
  EnsembleStatistics(values.leftCols(1), &mean, &variance);
  EXPECT_EQ(variance, Eigen::VectorXd::Zero(2));
  EXPECT_THROW(EnsembleStatistics(Eigen::MatrixXf(0, 0), &mean, &variance), std::invalid_argument);
}

TEST(EnsembleStatistics, GatherHeadValuesStacksTheHeadsOfOneSample) {
  math::Rng init(4);
  const BootstrappedQNetwork net(kObs, kActions, kHeads, SmallConfig(), init);
  BootstrappedForward f;
  Eigen::MatrixXf x(kObs, 2);
  x << 0.5f, -1.0f, 2.0f, 0.1f, -0.3f, 1.5f;
  net.Forward(x, &f);
  Eigen::MatrixXf values;
  GatherHeadValues(f, 1, &values);
  ASSERT_EQ(values.rows(), kActions);
  ASSERT_EQ(values.cols(), kHeads);
  for (int k = 0; k < kHeads; ++k) EXPECT_EQ(values.col(k), f.HeadValues(k, 1));
}

}  // namespace
}  // namespace swarm::core::learning
