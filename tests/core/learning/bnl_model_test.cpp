#include "core/learning/bnl_model.hpp"

#include <gtest/gtest.h>

#include <random>

namespace swarm::core::learning {
namespace {

// Random sparse binary contexts, as Mushroom's one-hot rows.
Eigen::VectorXf RandomContext(int dim, math::Rng& rng) {
  std::bernoulli_distribution on(0.2);
  Eigen::VectorXf x(dim);
  for (int i = 0; i < dim; ++i) x[i] = on(rng) ? 1.0f : 0.0f;
  return x;
}

BnlModelConfig SmallConfig(int nn_interval, int blr_interval) {
  BnlModelConfig c;
  c.network.hidden_sizes = {8};
  c.network.batch_size = 32;
  c.network.steps_per_retrain = 5;
  c.nn_update_interval = nn_interval;
  c.blr_update_interval = blr_interval;
  return c;
}

void ExpectSamePosterior(const math::BayesLinReg& a, const math::BayesLinReg& b, double tol) {
  EXPECT_EQ(a.Count(), b.Count());
  EXPECT_NEAR(a.A(), b.A(), tol);
  EXPECT_NEAR(a.B(), b.B(), tol * std::max(1.0, std::abs(b.B())));
  EXPECT_LT((a.Mean() - b.Mean()).norm(), tol * std::max(1.0, b.Mean().norm()));
  const Eigen::MatrixXd la = a.PrecisionCholesky().triangularView<Eigen::Lower>();
  const Eigen::MatrixXd lb = b.PrecisionCholesky().triangularView<Eigen::Lower>();
  const Eigen::MatrixXd pa = la * la.transpose();
  const Eigen::MatrixXd pb = lb * lb.transpose();
  EXPECT_LT((pa - pb).norm(), tol * pb.norm());
}

TEST(BnlModel, RefitEqualsIncrementalUpdates) {
  math::Rng init(1), rng(2);
  BnlModel model(12, 3, SmallConfig(1000, 1), init);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int t = 0; t < 300; ++t) {
    const Eigen::VectorXf x = RandomContext(12, rng);
    model.Observe(x, t % 3, x.sum() * 0.3 - (t % 3) + noise(rng), rng);
  }
  std::vector<math::BayesLinReg> incremental(model.Posteriors().begin(), model.Posteriors().end());
  model.RefitPosteriors();
  // The features are float network outputs: a one-context pass and the all-data pass may round
  // differently (~1e-7 relative), so the posteriors agree to float, not double, precision. (The
  // BLR algebra itself is exact to 1e-9: tests/core/math.)
  for (std::size_t a = 0; a < incremental.size(); ++a) {
    SCOPED_TRACE(a);
    ExpectSamePosterior(incremental[a], model.Posteriors()[a], 1e-5);
  }
}

TEST(BnlModel, QueuedUpdatesAreAppliedAtTheInterval) {
  math::Rng init_a(3), init_b(3), rng_a(4), rng_b(4), data(5);
  BnlModel every(10, 2, SmallConfig(1000, 1), init_a);
  BnlModel batched(10, 2, SmallConfig(1000, 7), init_b);
  for (int t = 1; t <= 70; ++t) {
    const Eigen::VectorXf x = RandomContext(10, data);
    const double r = x[0] - x[1];
    every.Observe(x, t % 2, r, rng_a);
    batched.Observe(x, t % 2, r, rng_b);
    EXPECT_EQ(batched.PendingUpdates(), t % 7);
    if (t % 7 == 0) {
      for (int a = 0; a < 2; ++a)
        ExpectSamePosterior(batched.Posteriors()[a], every.Posteriors()[a], 1e-9);
    }
  }
}

TEST(BnlModel, RetrainRefitsOnNewFeatures) {
  math::Rng init(6), rng(7);
  BnlModel model(10, 2, SmallConfig(25, 1), init);
  const Eigen::VectorXd before = model.Network().Net().Params().cast<double>();
  for (int t = 0; t < 25; ++t) model.Observe(RandomContext(10, rng), t % 2, 1.0 * (t % 2), rng);
  // Observation 25 triggered a retrain: the network changed and the posteriors, refit on the new
  // features, equal a fresh refit.
  EXPECT_GT((model.Network().Net().Params().cast<double>() - before).norm(), 0.0);
  std::vector<math::BayesLinReg> after(model.Posteriors().begin(), model.Posteriors().end());
  model.RefitPosteriors();
  for (int a = 0; a < 2; ++a)
    ExpectSamePosterior(after[static_cast<std::size_t>(a)], model.Posteriors()[a], 1e-12);
  EXPECT_EQ(model.Posteriors()[0].Count() + model.Posteriors()[1].Count(), 25);
}

TEST(BnlModel, RejectsBadConfig) {
  math::Rng init(1);
  EXPECT_THROW(BnlModel(10, 2, SmallConfig(0, 1), init), std::invalid_argument);
  EXPECT_THROW(BnlModel(10, 2, SmallConfig(10, 0), init), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::learning
