#include "core/learning/thompson.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/math/bayes_linreg.hpp"

namespace swarm::core::learning {
namespace {

// Density of the Student-t marginal of w' phi for a 1-D NIG posterior: 2a degrees of freedom,
// location mu, scale sqrt(b / (a * Lambda)).
double StudentTDensity(double x, double nu, double loc, double scale) {
  const double z = (x - loc) / scale;
  const double log_c =
      std::lgamma((nu + 1) / 2) - std::lgamma(nu / 2) - 0.5 * std::log(nu * M_PI) - std::log(scale);
  return std::exp(log_c - (nu + 1) / 2 * std::log1p(z * z / nu));
}

struct Marginal {
  double nu, loc, scale;
};

Marginal MarginalOf(const math::BayesLinReg& arm) {
  const double precision = arm.PrecisionCholesky()(0, 0) * arm.PrecisionCholesky()(0, 0);
  return {2 * arm.A(), arm.Mean()[0], std::sqrt(arm.B() / (arm.A() * precision))};
}

// P(X1 > X0) for independent t variables, by quadrature on a fine grid: the integral of
// f0(x) * (1 - F1(x)), with F1 accumulated by the trapezoid rule.
double ProbabilitySecondIsLarger(const Marginal& m0, const Marginal& m1) {
  const double lo = std::min(m0.loc, m1.loc) - 40 * std::max(m0.scale, m1.scale);
  const double hi = std::max(m0.loc, m1.loc) + 40 * std::max(m0.scale, m1.scale);
  const int n = 400000;
  const double h = (hi - lo) / n;
  double cdf1 = 0.0, prob = 0.0;
  double f1_prev = StudentTDensity(lo, m1.nu, m1.loc, m1.scale);
  for (int i = 1; i <= n; ++i) {
    const double x = lo + i * h;
    const double f1 = StudentTDensity(x, m1.nu, m1.loc, m1.scale);
    cdf1 += 0.5 * (f1 + f1_prev) * h;
    f1_prev = f1;
    prob += StudentTDensity(x, m0.nu, m0.loc, m0.scale) * (1.0 - cdf1) * h;
  }
  return prob;
}

TEST(Thompson, PicksArmsWithTheirPosteriorProbabilityOfBeingBest) {
  // Two 1-D posteriors with overlapping predictive distributions.
  const math::BayesLinRegConfig prior{1, 0.25, 6.0, 6.0};
  std::vector<math::BayesLinReg> arms(2, math::BayesLinReg(prior));
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(1);
  const double ys0[] = {0.9, 1.4, 0.3, 1.1, 0.8, 1.2};
  const double ys1[] = {1.6, 0.2, 1.9};
  for (double y : ys0) arms[0].Update(one, y);
  for (double y : ys1) arms[1].Update(one, y);
  const double p1 = ProbabilitySecondIsLarger(MarginalOf(arms[0]), MarginalOf(arms[1]));
  ASSERT_GT(p1, 0.2);
  ASSERT_LT(p1, 0.8);

  math::Rng rng(42);
  DecisionWorkspace ws;
  const int n = 40000;
  int chose1 = 0;
  for (int k = 0; k < n; ++k) chose1 += SelectThompson({}, arms, one, rng, &ws);
  const double rate = static_cast<double>(chose1) / n;
  EXPECT_NEAR(rate, p1, 5 * std::sqrt(p1 * (1 - p1) / n));
}

TEST(Thompson, IdenticalPosteriorsAreAFairCoin) {
  const math::BayesLinRegConfig prior{3, 0.25, 6.0, 6.0};
  std::vector<math::BayesLinReg> arms(2, math::BayesLinReg(prior));
  Eigen::VectorXd phi(3);
  phi << 0.5, -0.2, 1.0;
  math::Rng rng(8);
  DecisionWorkspace ws;
  const int n = 20000;
  int chose1 = 0;
  for (int k = 0; k < n; ++k) chose1 += SelectThompson({}, arms, phi, rng, &ws);
  EXPECT_NEAR(static_cast<double>(chose1) / n, 0.5, 5 * std::sqrt(0.25 / n));
}

}  // namespace
}  // namespace swarm::core::learning
