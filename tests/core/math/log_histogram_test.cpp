// Quantiles of the log histogram against the exact nearest-rank quantiles of the same samples,
// within the documented bin resolution; persistence through Counts()/Restore().
#include "core/math/log_histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace swarm::core::math {
namespace {

double ExactQuantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto rank = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(q * v.size())));
  return v[rank - 1];
}

TEST(LogHistogramTest, QuantilesWithinTheBinResolutionOfTheExactOnes) {
  LogHistogram h(1.0, 1e9, 50);
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> latency(std::log(300.0), 1.2);  // ~ microseconds
  std::vector<double> xs;
  for (int i = 0; i < 20000; ++i) {
    xs.push_back(latency(rng));
    h.Add(xs.back());
  }
  const double tolerance = std::pow(10.0, 1.0 / 100.0) - 1.0;  // 2.3 %
  for (double q : {0.0, 0.1, 0.5, 0.9, 0.99, 0.999, 1.0}) {
    const double exact = ExactQuantile(xs, q);
    EXPECT_NEAR(h.Quantile(q) / exact, 1.0, tolerance + 1e-12) << "q = " << q;
  }
  EXPECT_EQ(h.Count(), 20000u);
}

TEST(LogHistogramTest, OutOfRangeValuesLandInTheEndBinsAndEmptyIsZero) {
  LogHistogram h(1.0, 100.0, 10);
  EXPECT_EQ(h.Quantile(0.5), 0.0);
  h.Add(0.0);
  h.Add(-3.0);
  h.Add(1e6);
  EXPECT_EQ(h.Quantile(0.0), 1.0);    // underflow answers min
  EXPECT_EQ(h.Quantile(1.0), 100.0);  // overflow answers max
  EXPECT_EQ(h.Counts().front(), 2u);
  EXPECT_EQ(h.Counts().back(), 1u);
  EXPECT_EQ(h.Counts().size(), 22u);  // 2 decades x 10 + 2
}

TEST(LogHistogramTest, RestoreGivesTheSameQuantilesAndRefusesAnotherShape) {
  LogHistogram a(1.0, 1e6, 20);
  for (int i = 1; i <= 1000; ++i) a.Add(i * 3.0);
  LogHistogram b(1.0, 1e6, 20);
  b.Restore(a.Counts());
  EXPECT_EQ(b.Count(), 1000u);
  EXPECT_EQ(b.Quantile(0.99), a.Quantile(0.99));
  EXPECT_THROW(b.Restore(std::vector<std::uint64_t>(3, 1)), std::invalid_argument);
  EXPECT_THROW(LogHistogram(0.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(LogHistogram(2.0, 1.0, 10), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::math
