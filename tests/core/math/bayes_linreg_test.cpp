#include "core/math/bayes_linreg.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/math/information_gain.hpp"

namespace swarm::core::math {
namespace {

// Random features (d x n) and targets y = w' phi + noise, from a seeded engine.
struct Data {
  Eigen::MatrixXd phi;
  Eigen::VectorXd y;
};

Data MakeData(int d, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Data data{Eigen::MatrixXd(d, n), Eigen::VectorXd(n)};
  Eigen::VectorXd w(d);
  for (int i = 0; i < d; ++i) w(i) = normal(rng);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < d; ++i) data.phi(i, j) = normal(rng);
    data.y(j) = w.dot(data.phi.col(j)) + 0.5 * normal(rng);
  }
  return data;
}

// The textbook NIG posterior, with Sigma formed by explicit inversion.
struct ClosedForm {
  Eigen::MatrixXd precision;
  Eigen::MatrixXd sigma;
  Eigen::VectorXd mu;
  double a;
  double b;
};

ClosedForm BatchPosterior(const BayesLinRegConfig& c, const Data& data) {
  ClosedForm f;
  const int d = c.dim;
  const Eigen::MatrixXd lambda0 = c.lambda_prior * Eigen::MatrixXd::Identity(d, d);
  const Eigen::VectorXd mu0 = Eigen::VectorXd::Zero(d);
  f.precision = lambda0 + data.phi * data.phi.transpose();
  f.sigma = f.precision.inverse();
  f.mu = f.sigma * (lambda0 * mu0 + data.phi * data.y);
  f.a = c.a0 + 0.5 * static_cast<double>(data.y.size());
  f.b = c.b0 + 0.5 * (data.y.squaredNorm() + mu0.dot(lambda0 * mu0) - f.mu.dot(f.precision * f.mu));
  return f;
}

Eigen::MatrixXd Precision(const BayesLinReg& m) {
  const Eigen::MatrixXd l = m.PrecisionCholesky().triangularView<Eigen::Lower>();
  return l * l.transpose();
}

double RelErr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

TEST(BayesLinReg, PriorIsNig) {
  const BayesLinRegConfig c{4, 0.25, 6.0, 6.0};
  const BayesLinReg m(c);
  EXPECT_EQ(m.Count(), 0);
  EXPECT_TRUE(m.Mean().isZero());
  EXPECT_LT(RelErr(Precision(m), 0.25 * Eigen::MatrixXd::Identity(4, 4)), 1e-15);
  EXPECT_DOUBLE_EQ(m.A(), 6.0);
  EXPECT_DOUBLE_EQ(m.B(), 6.0);
  EXPECT_DOUBLE_EQ(m.NoiseVariance(), 6.0 / 5.0);
}

TEST(BayesLinReg, SequentialUpdatesEqualClosedFormBatchPosterior) {
  const BayesLinRegConfig c{6, 0.25, 6.0, 6.0};
  const Data data = MakeData(6, 200, 11);
  BayesLinReg m(c);
  for (int j = 0; j < data.y.size(); ++j) m.Update(data.phi.col(j), data.y(j));
  const ClosedForm f = BatchPosterior(c, data);
  EXPECT_EQ(m.Count(), 200);
  EXPECT_LT(RelErr(m.Mean(), f.mu), 1e-9);
  EXPECT_LT(RelErr(Precision(m), f.precision), 1e-9);
  EXPECT_NEAR(m.A(), f.a, 1e-12);
  EXPECT_NEAR(m.B(), f.b, 1e-9 * f.b);
}

TEST(BayesLinReg, RefitEqualsSequentialUpdatesAndClosedForm) {
  const BayesLinRegConfig c{5, 0.5, 2.0, 3.0};
  const Data data = MakeData(5, 120, 12);
  BayesLinReg seq(c);
  for (int j = 0; j < data.y.size(); ++j) seq.Update(data.phi.col(j), data.y(j));
  BayesLinReg refit(c);
  refit.Update(Eigen::VectorXd::Ones(5), 100.0);  // stale state that Refit must discard
  refit.Refit(data.phi, data.y);
  const ClosedForm f = BatchPosterior(c, data);
  EXPECT_EQ(refit.Count(), seq.Count());
  EXPECT_LT(RelErr(refit.Mean(), seq.Mean()), 1e-10);
  EXPECT_LT(RelErr(refit.PrecisionCholesky(), seq.PrecisionCholesky()), 1e-10);
  EXPECT_NEAR(refit.B(), seq.B(), 1e-9 * seq.B());
  EXPECT_LT(RelErr(refit.Mean(), f.mu), 1e-9);
  // The refitted model keeps absorbing updates.
  refit.Update(data.phi.col(0), 1.0);
  seq.Update(data.phi.col(0), 1.0);
  EXPECT_LT(RelErr(refit.Mean(), seq.Mean()), 1e-10);
}

TEST(BayesLinReg, RefitWithNoDataIsPrior) {
  const BayesLinRegConfig c{3, 0.25, 6.0, 6.0};
  BayesLinReg m(c);
  m.Update(Eigen::VectorXd::Ones(3), 2.0);
  m.Refit(Eigen::MatrixXd(3, 0), Eigen::VectorXd(0));
  EXPECT_EQ(m.Count(), 0);
  EXPECT_TRUE(m.Mean().isZero());
  EXPECT_DOUBLE_EQ(m.B(), 6.0);
}

TEST(BayesLinReg, PredictionsMatchExplicitSigma) {
  const BayesLinRegConfig c{7, 0.25, 6.0, 6.0};
  const Data data = MakeData(7, 50, 13);
  BayesLinReg m(c);
  m.Refit(data.phi, data.y);
  const ClosedForm f = BatchPosterior(c, data);
  const Data probe = MakeData(7, 5, 14);
  Eigen::VectorXd ws;
  for (int j = 0; j < 5; ++j) {
    const Eigen::VectorXd phi = probe.phi.col(j);
    const double zeta2_ref = phi.dot(f.sigma * phi);  // Eq. 7
    double mean = 0.0;
    double zeta2 = 0.0;
    m.Predict(phi, &mean, &zeta2, &ws);
    EXPECT_NEAR(mean, f.mu.dot(phi), 1e-10);
    EXPECT_NEAR(zeta2, zeta2_ref, 1e-10 * zeta2_ref);
    EXPECT_NEAR(m.EpistemicVariance(phi, &ws), zeta2_ref, 1e-10 * zeta2_ref);
    EXPECT_NEAR(m.PredictMean(phi), mean, 1e-14);
    double scaled = 0.0;
    m.Predict(phi, PosteriorScale::kNoiseScaled, &mean, &scaled, &ws);
    const double noise = f.b / (f.a - 1.0);
    EXPECT_NEAR(m.NoiseVariance(), noise, 1e-10 * noise);
    EXPECT_NEAR(scaled, noise * zeta2_ref, 1e-9 * noise * zeta2_ref);
  }
}

// PredictEach over several posteriors (d = 9: a partial SIMD block) gives each posterior's own
// Predict, which the test above ties to the explicit Sigma.
TEST(BayesLinReg, PredictEachEqualsOnePredictPerPosterior) {
  const int d = 9;
  std::vector<BayesLinReg> models;
  for (int a = 0; a < 7; ++a) {
    models.emplace_back(BayesLinRegConfig{d, 0.25, 6.0, 6.0});
    const Data data = MakeData(d, 20 + 5 * a, 100 + static_cast<std::uint64_t>(a));
    for (Eigen::Index j = 0; j < data.y.size(); ++j) models.back().Update(data.phi.col(j), data.y(j));
  }
  const Eigen::VectorXd phi = MakeData(d, 1, 99).phi.col(0);
  Eigen::VectorXd mean, zeta2, ws;
  Eigen::MatrixXd solves;
  for (PosteriorScale scale : {PosteriorScale::kUnit, PosteriorScale::kNoiseScaled}) {
    BayesLinReg::PredictEach(models, phi, scale, &mean, &zeta2, &solves);
    ASSERT_EQ(zeta2.size(), 7);
    for (int a = 0; a < 7; ++a) {
      double one_mean = 0.0;
      double one_zeta2 = 0.0;
      models[static_cast<std::size_t>(a)].Predict(phi, scale, &one_mean, &one_zeta2, &ws);
      // The same kernel on the same padded phi: equal bits, asserted to 4 ulp so that the
      // test states the contract (one Predict's numbers), not an instruction schedule.
      EXPECT_DOUBLE_EQ(mean[a], one_mean);
      EXPECT_DOUBLE_EQ(zeta2[a], one_zeta2);
    }
  }
  BayesLinReg::PredictEach(models, phi, PosteriorScale::kUnit, nullptr, &zeta2, &solves);
  EXPECT_EQ(zeta2.size(), 7);
  EXPECT_THROW(BayesLinReg::PredictEach(models, Eigen::VectorXd::Zero(d + 1), PosteriorScale::kUnit,
                                        &mean, &zeta2, &solves),
               std::invalid_argument);
}

// 10^6 Cholesky rank-one updates stay finite, positive definite and equal to the precision
// accumulated directly as lambda I + sum phi phi'.
TEST(BayesLinReg, MillionRankOneUpdatesStayPositiveDefiniteAndAccurate) {
  constexpr int kDim = 8;
  constexpr int kSteps = 1'000'000;
  const BayesLinRegConfig c{kDim, 0.25, 6.0, 6.0};
  BayesLinReg m(c);
  Rng rng(15);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Matrix<double, kDim, kDim> precision =
      c.lambda_prior * Eigen::Matrix<double, kDim, kDim>::Identity();
  Eigen::Matrix<double, kDim, 1> phi_y = Eigen::Matrix<double, kDim, 1>::Zero();
  Eigen::VectorXd phi(kDim);
  const auto start = std::chrono::steady_clock::now();
  for (int t = 0; t < kSteps; ++t) {
    // Correlated, badly scaled features (one nearly collinear pair) stress the factor.
    for (int i = 0; i < kDim; ++i) phi(i) = normal(rng) * (i == 0 ? 100.0 : 1.0);
    phi(1) = phi(0) * 0.01 + 1e-2 * normal(rng);
    const double y = 0.3 * phi(0) - phi(2) + normal(rng);
    m.Update(phi, y);
    precision.noalias() += phi * phi.transpose();
    phi_y += y * phi;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 10.0);
  const Eigen::MatrixXd& l = m.PrecisionCholesky();
  EXPECT_TRUE(l.allFinite());
  EXPECT_TRUE((l.diagonal().array() > 0.0).all());
  EXPECT_TRUE(m.Mean().allFinite());
  EXPECT_LT(RelErr(Precision(m), precision), 1e-9);
  const Eigen::VectorXd mu_ref = precision.llt().solve(phi_y);
  EXPECT_LT(RelErr(m.Mean(), mu_ref), 1e-6);
  // The inverse factor, updated alongside L by its own recursion, still gives the closed-form
  // epistemic variance phi' Lambda^-1 phi (to 1e-6, as the mean) at the unit vectors, the least
  // observed direction of the collinear pair (phi_1 - 0.01 phi_0 has variance 1e-4 in the
  // data) and the best observed one.
  Eigen::VectorXd ws;
  const Eigen::LLT<Eigen::MatrixXd> precision_llt(Eigen::MatrixXd{precision});
  Eigen::VectorXd probe(kDim);
  for (int k = 0; k < kDim + 2; ++k) {
    probe.setZero();
    if (k < kDim) {
      probe(k) = 1.0;
    } else if (k == kDim) {
      probe << -0.01, 1.0, 0, 0, 0, 0, 0, 0;
    } else {
      probe << 1.0, 0.01, 0, 0, 0, 0, 0, 0;
    }
    const Eigen::VectorXd q = precision_llt.solve(probe);
    double mean = 0.0;
    double zeta2 = 0.0;
    m.Predict(probe, &mean, &zeta2, &ws);
    EXPECT_NEAR(zeta2, probe.dot(q), 1e-6 * probe.dot(q)) << "probe " << k;
  }
  // The regression itself converged to the generating weights.
  EXPECT_NEAR(m.Mean()(0), 0.3, 1e-2);
  EXPECT_NEAR(m.Mean()(2), -1.0, 1e-2);
  EXPECT_NEAR(m.NoiseVariance(), 1.0, 1e-2);
}

// Thompson draws: w is Student-t with mean mu and covariance b/(a-1) Sigma; sigma^2 ~ IG(a, b).
TEST(BayesLinReg, ThompsonDrawsMatchPosteriorMoments) {
  const BayesLinRegConfig c{3, 0.25, 6.0, 6.0};
  const Data data = MakeData(3, 30, 16);
  BayesLinReg m(c);
  m.Refit(data.phi, data.y);
  const ClosedForm f = BatchPosterior(c, data);
  const Eigen::MatrixXd cov_ref = (f.b / (f.a - 1.0)) * f.sigma;
  constexpr int kDraws = 200'000;
  Rng rng(17);
  Eigen::VectorXd w;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(3);
  Eigen::MatrixXd sum_sq = Eigen::MatrixXd::Zero(3, 3);
  double sigma2_sum = 0.0;
  for (int k = 0; k < kDraws; ++k) {
    sigma2_sum += m.SampleWeights(rng, &w);
    sum += w;
    sum_sq.noalias() += w * w.transpose();
  }
  const Eigen::VectorXd mean = sum / kDraws;
  const Eigen::MatrixXd cov = sum_sq / kDraws - mean * mean.transpose();
  const Eigen::VectorXd sd = cov_ref.diagonal().cwiseSqrt();
  for (int i = 0; i < 3; ++i) {
    // Standard error of the mean is sd / sqrt(N); allow 5 of them.
    EXPECT_NEAR(mean(i), f.mu(i), 5.0 * sd(i) / std::sqrt(kDraws));
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(cov(i, j) / (sd(i) * sd(j)), cov_ref(i, j) / (sd(i) * sd(j)), 0.02);
    }
  }
  EXPECT_NEAR(sigma2_sum / kDraws, f.b / (f.a - 1.0), 0.01 * f.b / (f.a - 1.0));
}

TEST(BayesLinReg, SampleValueIsDeterministicGivenSeed) {
  const BayesLinRegConfig c{4, 0.25, 6.0, 6.0};
  const Data data = MakeData(4, 20, 18);
  BayesLinReg m(c);
  m.Refit(data.phi, data.y);
  Rng rng1(5);
  Rng rng2(5);
  Eigen::VectorXd ws1;
  Eigen::VectorXd ws2;
  const Eigen::VectorXd phi = data.phi.col(0);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(m.SampleValue(phi, rng1, &ws1), m.SampleValue(phi, rng2, &ws2));
  }
}

// Eq. 8: I = 0.5 log(det(Lambda + phi phi' / sigma^2) / det(Lambda)) = 0.5 log(1 + zeta2/sigma2).
TEST(BayesLinReg, InformationGainEqualsDeterminantForm) {
  const BayesLinRegConfig c{5, 0.25, 6.0, 6.0};
  const Data data = MakeData(5, 25, 19);
  BayesLinReg m(c);
  m.Refit(data.phi, data.y);
  const Eigen::MatrixXd precision = Precision(m);
  const Eigen::VectorXd phi = MakeData(5, 1, 20).phi.col(0);
  Eigen::VectorXd ws;
  const double zeta2 = m.EpistemicVariance(phi, &ws);
  for (double sigma2 : {0.1, 1.0, 7.5}) {
    const Eigen::MatrixXd posterior = precision + phi * phi.transpose() / sigma2;
    const double det_form =
        0.5 * (std::log(posterior.determinant()) - std::log(precision.determinant()));
    EXPECT_NEAR(GaussianInformationGain(zeta2, sigma2), det_form, 1e-10);
    EXPECT_NEAR(IdsInformationGain(zeta2, sigma2), 2.0 * det_form + 1e-5, 1e-10);
  }
  EXPECT_DOUBLE_EQ(GaussianInformationGain(0.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(IdsInformationGain(0.0, 1.0, 0.0), 0.0);
  EXPECT_THROW(GaussianInformationGain(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(GaussianInformationGain(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(GaussianInformationGain(std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW(IdsInformationGain(1.0, -1.0), std::invalid_argument);
}

// An arm whose rewards are always 0 keeps b = b0 while a grows, so b/(a-1) -> 0 (DESIGN.md §6):
// the scaled epistemic variance shrinks with it, which keeps zeta2/sigma2 bounded.
TEST(BayesLinReg, ZeroRewardArmKeepsScaledRatioBounded) {
  const BayesLinRegConfig c{3, 0.25, 6.0, 6.0};
  BayesLinReg m(c);
  const Data data = MakeData(3, 400, 21);
  Eigen::VectorXd ws;
  for (int j = 0; j < 400; ++j) m.Update(data.phi.col(j), 0.0);
  EXPECT_DOUBLE_EQ(m.B(), 6.0);
  EXPECT_NEAR(m.NoiseVariance(), 6.0 / (6.0 + 200.0 - 1.0), 1e-12);
  double mean = 0.0;
  double zeta2 = 0.0;
  double scaled = 0.0;
  m.Predict(data.phi.col(0), &mean, &zeta2, &ws);
  m.Predict(data.phi.col(0), PosteriorScale::kNoiseScaled, &mean, &scaled, &ws);
  EXPECT_NEAR(scaled / m.NoiseVariance(), zeta2, 1e-12);
}

TEST(BayesLinReg, StateRoundTrips) {
  const BayesLinRegConfig c{4, 0.25, 6.0, 6.0};
  const Data data = MakeData(4, 30, 22);
  BayesLinReg m(c);
  m.Refit(data.phi, data.y);
  BayesLinReg copy(c);
  copy.SetState(m.State());
  EXPECT_EQ(copy.Count(), m.Count());
  EXPECT_LT(RelErr(copy.Mean(), m.Mean()), 1e-15);
  EXPECT_DOUBLE_EQ(copy.A(), m.A());
  EXPECT_DOUBLE_EQ(copy.B(), m.B());
  BayesLinRegState bad = m.State();
  bad.precision_cholesky(1, 1) = -1.0;
  EXPECT_THROW(copy.SetState(bad), std::invalid_argument);
  bad = m.State();
  bad.phi_y.resize(3);
  EXPECT_THROW(copy.SetState(bad), std::invalid_argument);
}

TEST(BayesLinReg, RejectsBadInput) {
  EXPECT_THROW(BayesLinReg(BayesLinRegConfig{0, 0.25, 6.0, 6.0}), std::invalid_argument);
  EXPECT_THROW(BayesLinReg(BayesLinRegConfig{3, 0.0, 6.0, 6.0}), std::invalid_argument);
  EXPECT_THROW(BayesLinReg(BayesLinRegConfig{3, 0.25, -1.0, 6.0}), std::invalid_argument);
  EXPECT_THROW(BayesLinReg(BayesLinRegConfig{3, 0.25, 6.0, std::nan("")}), std::invalid_argument);
  BayesLinReg m(BayesLinRegConfig{3, 0.25, 6.0, 6.0});
  Eigen::VectorXd ws;
  EXPECT_THROW(m.Update(Eigen::VectorXd::Ones(2), 1.0), std::invalid_argument);
  EXPECT_THROW(m.Update(Eigen::VectorXd::Ones(3), std::nan("")), std::invalid_argument);
  EXPECT_THROW(m.Refit(Eigen::MatrixXd::Ones(3, 4), Eigen::VectorXd::Ones(3)),
               std::invalid_argument);
  EXPECT_THROW(m.Refit(Eigen::MatrixXd::Ones(2, 4), Eigen::VectorXd::Ones(4)),
               std::invalid_argument);
  EXPECT_THROW(m.EpistemicVariance(Eigen::VectorXd::Ones(4), &ws), std::invalid_argument);
  BayesLinReg small_a(BayesLinRegConfig{3, 0.25, 0.5, 1.0});
  EXPECT_THROW(small_a.NoiseVariance(), std::logic_error);
}

// Refit's strong guarantee (issue 21): Phi Phi' that overflows to infinity (finite phi of 1e200)
// is refused, and the posterior fitted before stays exactly as it was.
TEST(BayesLinReg, AFailedRefitLeavesThePosteriorUnchanged) {
  BayesLinReg m(BayesLinRegConfig{3, 0.25, 6.0, 6.0});
  const Eigen::MatrixXd phi = (Eigen::MatrixXd(3, 4) << 1, 0, 2, 1, 0, 1, 1, -1, 3, 1, 0, 2)
                                  .finished();
  m.Refit(phi, Eigen::Vector4d(0.5, -1.0, 2.0, 0.25));
  const BayesLinRegState before = m.State();
  const Eigen::VectorXd mean = m.Mean();
  const double b = m.B();
  EXPECT_THROW(m.Refit(Eigen::MatrixXd::Constant(3, 2, 1e200), Eigen::Vector2d(1.0, 1.0)),
               std::invalid_argument);
  EXPECT_EQ(m.PrecisionCholesky(), before.precision_cholesky);
  EXPECT_EQ(m.State().phi_y, before.phi_y);
  EXPECT_EQ(m.Count(), before.count);
  EXPECT_EQ(m.Mean(), mean);
  EXPECT_EQ(m.B(), b);
  // And the next good Refit still works from there.
  m.Refit(phi, Eigen::Vector4d(0.5, -1.0, 2.0, 0.25));
  EXPECT_EQ(m.PrecisionCholesky(), before.precision_cholesky);
}

}  // namespace
}  // namespace swarm::core::math
