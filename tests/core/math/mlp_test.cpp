#include "core/math/mlp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/math/adam.hpp"
#include "core/math/loss.hpp"
#include "core/math/rmsprop.hpp"

namespace swarm::core::math {
namespace {

using MlpD = Mlp<double>;
using MlpF = Mlp<float>;

Eigen::MatrixXd RandomMatrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

double Loss(const MlpD& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& target) {
  MlpD::Workspace ws;
  net.Forward(x, &ws);
  Eigen::MatrixXd dl_dy;
  return MeanSquaredError<double>(ws.Output(), target, &dl_dy);
}

// Backward's parameter and input gradients against central finite differences, for several
// layer shapes (no hidden layer, one, two, three).
TEST(Mlp, GradientsMatchFiniteDifferences) {
  const std::vector<std::vector<int>> shapes = {{4, 3}, {3, 6, 2}, {5, 7, 6, 3}, {2, 4, 4, 4, 1}};
  Rng rng(1);
  for (const std::vector<int>& shape : shapes) {
    SCOPED_TRACE(::testing::PrintToString(shape));
    MlpD net(shape, MlpInitConfig{WeightInit::kHeNormal, 0.1, 0.05, 1.0}, rng);
    const Eigen::MatrixXd x = RandomMatrix(shape.front(), 6, rng);
    const Eigen::MatrixXd target = RandomMatrix(shape.back(), 6, rng);
    MlpD::Workspace ws;
    net.Forward(x, &ws);
    Eigen::MatrixXd dl_dy;
    MeanSquaredError<double>(ws.Output(), target, &dl_dy);
    Eigen::VectorXd grad;
    Eigen::MatrixXd dl_dx;
    net.Backward(x, dl_dy, &ws, &grad, &dl_dx);
    ASSERT_EQ(grad.size(), net.NumParams());
    const double h = 1e-6;
    for (Eigen::Index i = 0; i < net.NumParams(); ++i) {
      MlpD plus = net;
      MlpD minus = net;
      plus.MutableParams()(i) += h;
      minus.MutableParams()(i) -= h;
      const double fd = (Loss(plus, x, target) - Loss(minus, x, target)) / (2 * h);
      EXPECT_NEAR(grad(i), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "param " << i;
    }
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      Eigen::MatrixXd xp = x;
      Eigen::MatrixXd xm = x;
      xp.data()[i] += h;
      xm.data()[i] -= h;
      const double fd = (Loss(net, xp, target) - Loss(net, xm, target)) / (2 * h);
      EXPECT_NEAR(dl_dx.data()[i], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "input " << i;
    }
  }
}

// Masked loss gradient flows only through the masked outputs (the bandit loss).
TEST(Mlp, MaskedLossGradientMatchesFiniteDifferences) {
  Rng rng(2);
  MlpD net({3, 5, 2}, MlpInitConfig{WeightInit::kHeUniform, 0.1, 0.0, 1.0}, rng);
  const Eigen::MatrixXd x = RandomMatrix(3, 8, rng);
  Eigen::MatrixXd target = RandomMatrix(2, 8, rng);
  Eigen::MatrixXd mask = Eigen::MatrixXd::Zero(2, 8);
  for (int j = 0; j < 8; ++j) {
    mask(j % 2, j) = 1.0;
    target((j + 1) % 2, j) = std::nan("");  // never looked at
  }
  auto loss = [&](const MlpD& n) {
    MlpD::Workspace w;
    n.Forward(x, &w);
    Eigen::MatrixXd g;
    return MaskedMeanSquaredError<double>(w.Output(), target, mask, &g);
  };
  MlpD::Workspace ws;
  net.Forward(x, &ws);
  Eigen::MatrixXd dl_dy;
  const double l = MaskedMeanSquaredError<double>(ws.Output(), target, mask, &dl_dy);
  ASSERT_TRUE(std::isfinite(l));
  Eigen::VectorXd grad;
  net.Backward(x, dl_dy, &ws, &grad);
  for (Eigen::Index i = 0; i < net.NumParams(); ++i) {
    MlpD plus = net;
    MlpD minus = net;
    plus.MutableParams()(i) += 1e-6;
    minus.MutableParams()(i) -= 1e-6;
    const double fd = (loss(plus) - loss(minus)) / 2e-6;
    EXPECT_NEAR(grad(i), fd, 1e-6 * std::max(1.0, std::abs(fd)));
  }
}

TEST(Mlp, ForwardMatchesManualComputationAndFeaturesAreLastHidden) {
  Rng rng(3);
  MlpF net({4, 6, 3, 2}, MlpInitConfig{}, rng);
  const Eigen::MatrixXf x = RandomMatrix(4, 5, rng).cast<float>();
  MlpF::Workspace ws;
  net.Forward(x, &ws);
  const Eigen::MatrixXf h1 = ((net.Weight(1) * x).colwise() + net.Bias(1)).cwiseMax(0.0f);
  const Eigen::MatrixXf h2 = ((net.Weight(2) * h1).colwise() + net.Bias(2)).cwiseMax(0.0f);
  const Eigen::MatrixXf y = (net.Weight(3) * h2).colwise() + net.Bias(3);
  EXPECT_EQ(net.FeatureDim(), 3);
  EXPECT_EQ(ws.BatchSize(), 5);
  EXPECT_TRUE(ws.Features().isApprox(h2, 1e-6f));
  EXPECT_TRUE(ws.Output().isApprox(y, 1e-6f));
  // A batch of one gives the same column.
  MlpF::Workspace ws1;
  net.Forward(x.col(2), &ws1);
  EXPECT_TRUE(ws1.Output().col(0).isApprox(y.col(2), 1e-6f));
}

// ForwardFeatures stops before the output layer but leaves the features of a full Forward,
// bit for bit (the posterior refit and the actor rely on that equality).
TEST(Mlp, ForwardFeaturesEqualsForwardFeaturesExactly) {
  Rng rng(5);
  const MlpF net({4, 16, 12, 102}, MlpInitConfig{}, rng);
  const Eigen::MatrixXf x = RandomMatrix(4, 33, rng).cast<float>();
  MlpF::Workspace full;
  MlpF::Workspace hidden;
  net.Forward(x, &full);
  net.ForwardFeatures(x, &hidden);
  ASSERT_EQ(hidden.Features().rows(), 12);
  ASSERT_EQ(hidden.Features().cols(), 33);
  EXPECT_TRUE((hidden.Features().array() == full.Features().array()).all());
  EXPECT_THROW(MlpF({4, 3}).ForwardFeatures(x, &hidden), std::logic_error);
}

TEST(Mlp, ExportImportRoundTripsExactly) {
  Rng rng(4);
  const MlpF net({117, 50, 2}, MlpInitConfig{WeightInit::kHeUniform, 0.01, 0.0, 1.0}, rng);
  const MlpParams exported = net.Export();
  EXPECT_EQ(exported.layer_sizes, net.LayerSizes());
  EXPECT_EQ(exported.values.size(), static_cast<std::size_t>(117 * 50 + 50 + 50 * 2 + 2));
  const MlpF rebuilt(exported);
  EXPECT_EQ(rebuilt.LayerSizes(), net.LayerSizes());
  EXPECT_TRUE((rebuilt.Params().array() == net.Params().array()).all());
  MlpF other({117, 50, 2});
  other.Import(exported);
  EXPECT_TRUE((other.Params().array() == net.Params().array()).all());
  MlpF wrong({117, 49, 2});
  EXPECT_THROW(wrong.Import(exported), std::invalid_argument);
  MlpParams truncated = exported;
  truncated.values.pop_back();
  EXPECT_THROW(other.Import(truncated), std::invalid_argument);
  MlpParams nan_params = exported;
  nan_params.values[3] = std::nanf("");
  EXPECT_THROW(other.Import(nan_params), std::invalid_argument);
}

TEST(Mlp, InitialisationHasHeVarianceAndIsSeeded) {
  Rng rng_a(5);
  Rng rng_b(5);
  const MlpF a({400, 300, 1}, MlpInitConfig{WeightInit::kHeUniform, 0.02, 0.0, 1.0}, rng_a);
  const MlpF b({400, 300, 1}, MlpInitConfig{WeightInit::kHeUniform, 0.02, 0.0, 1.0}, rng_b);
  EXPECT_TRUE((a.Params().array() == b.Params().array()).all());
  const Eigen::ArrayXf w = Eigen::Map<const Eigen::ArrayXf>(a.Weight(1).data(), 400 * 300);
  const double var = (w - w.mean()).square().mean();
  EXPECT_NEAR(var, 2.0 / 400.0, 0.02 * 2.0 / 400.0);
  EXPECT_LE(w.abs().maxCoeff(), std::sqrt(6.0f / 400.0f));
  EXPECT_TRUE((a.Bias(1).array() == 0.02f).all());
  Rng rng_c(6);
  const MlpF normal({400, 300, 1}, MlpInitConfig{WeightInit::kHeNormal, 0.0, 0.0, 1.0}, rng_c);
  const Eigen::ArrayXf wn = Eigen::Map<const Eigen::ArrayXf>(normal.Weight(1).data(), 400 * 300);
  EXPECT_NEAR((wn - wn.mean()).square().mean(), 2.0 / 400.0, 0.02 * 2.0 / 400.0);
}

TEST(Mlp, CountsDeadUnits) {
  Rng rng(7);
  MlpF net({3, 6, 4, 1}, MlpInitConfig{WeightInit::kHeUniform, 0.0, 0.0, 1.0}, rng);
  net.MutableWeight(1).row(1).setZero();
  net.MutableBias(1)(1) = -1.0f;  // unit 1 of layer 1 never fires
  net.MutableBias(1)(4) = -1e6f;  // unit 4 of layer 1 never fires
  net.MutableWeight(2).row(0).setZero();
  net.MutableBias(2)(0) = 0.0f;  // ReLU(0) = 0: dead as well
  const Eigen::MatrixXf x = RandomMatrix(3, 64, rng).cast<float>();
  MlpF::Workspace ws;
  net.Forward(x, &ws);
  const std::vector<int> dead = DeadUnitsPerHiddenLayer(ws);
  ASSERT_EQ(dead.size(), 2u);
  EXPECT_EQ(dead[0], 2);
  EXPECT_EQ(dead[1], 1);
  EXPECT_EQ(CountDeadUnits<float>(Eigen::MatrixXf::Zero(5, 3)), 5);
}

// y = sin(x) on [-3, 3] is fitted to MSE < 0.01 by a float network with either optimiser.
template <typename Optimizer, typename Config>
double FitSine(const Config& config, double lr, int steps) {
  constexpr int kPoints = 256;
  Eigen::MatrixXf x(1, kPoints);
  Eigen::MatrixXf y(1, kPoints);
  for (int j = 0; j < kPoints; ++j) {
    x(0, j) = -3.0f + 6.0f * static_cast<float>(j) / (kPoints - 1);
    y(0, j) = std::sin(x(0, j));
  }
  Rng rng(8);
  MlpF net({1, 32, 32, 1}, MlpInitConfig{WeightInit::kHeUniform, 0.01, 0.0, 1.0}, rng);
  Optimizer opt(config, net.NumParams());
  MlpF::Workspace ws;
  Eigen::MatrixXf dl_dy;
  Eigen::VectorXf grad;
  for (int t = 0; t < steps; ++t) {
    net.Forward(x, &ws);
    MeanSquaredError<float>(ws.Output(), y, &dl_dy);
    net.Backward(x, dl_dy, &ws, &grad);
    opt.Step(lr, grad, net.MutableParams());
  }
  net.Forward(x, &ws);
  return MeanSquaredError<float>(ws.Output(), y, &dl_dy);
}

TEST(Mlp, FitsSineWithAdam) { EXPECT_LT((FitSine<Adam<float>>(AdamConfig{}, 1e-2, 2000)), 0.01); }

TEST(Mlp, FitsSineWithRmsProp) {
  EXPECT_LT((FitSine<RmsProp<float>>(RmsPropConfig{}, 1e-3, 3000)), 0.01);
}

TEST(Mlp, RejectsBadShapes) {
  EXPECT_THROW(MlpF({3}), std::invalid_argument);
  EXPECT_THROW(MlpF({3, 0, 1}), std::invalid_argument);
  const MlpF net({3, 4, 2});
  MlpF::Workspace ws;
  EXPECT_THROW(net.Forward(Eigen::MatrixXf::Zero(2, 5), &ws), std::invalid_argument);
  EXPECT_THROW(net.Forward(Eigen::MatrixXf::Zero(3, 0), &ws), std::invalid_argument);
  net.Forward(Eigen::MatrixXf::Zero(3, 5), &ws);
  Eigen::VectorXf grad;
  EXPECT_THROW(net.Backward(Eigen::MatrixXf::Zero(3, 5), Eigen::MatrixXf::Zero(2, 4), &ws, &grad),
               std::invalid_argument);
  EXPECT_THROW(net.Backward(Eigen::MatrixXf::Zero(3, 4), Eigen::MatrixXf::Zero(2, 4), &ws, &grad),
               std::invalid_argument);
  EXPECT_THROW(net.Weight(3), std::out_of_range);
  EXPECT_THROW(MlpF({3, 2}).FeatureDim(), std::logic_error);
}

}  // namespace
}  // namespace swarm::core::math
