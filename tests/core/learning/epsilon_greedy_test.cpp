#include "core/learning/epsilon_greedy.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace swarm::core::learning {
namespace {

TEST(EpsilonGreedy, GreedyIsArgmaxAndConsumesNoRandomness) {
  Eigen::VectorXd values(3);
  values << 0.2, 0.7, -1.0;
  math::Rng rng(3);
  const math::Rng before = rng;
  for (int k = 0; k < 100; ++k) EXPECT_EQ(EpsilonGreedyChoose({0.0}, values, rng), 1);
  EXPECT_TRUE(rng == before);
}

TEST(EpsilonGreedy, RatesMatchEpsilon) {
  // P(greedy) = 1 - eps + eps/|A|, every other action eps/|A|.
  Eigen::VectorXd values(3);
  values << 0.2, 0.7, -1.0;
  const double eps = 0.3;
  math::Rng rng(5);
  const int n = 60000;
  std::array<int, 3> counts{};
  for (int k = 0; k < n; ++k)
    ++counts[static_cast<std::size_t>(EpsilonGreedyChoose({eps}, values, rng))];
  const std::array<double, 3> p{eps / 3, 1.0 - eps + eps / 3, eps / 3};
  for (int a = 0; a < 3; ++a) {
    const double rate = static_cast<double>(counts[static_cast<std::size_t>(a)]) / n;
    const double se =
        std::sqrt(p[static_cast<std::size_t>(a)] * (1 - p[static_cast<std::size_t>(a)]) / n);
    EXPECT_NEAR(rate, p[static_cast<std::size_t>(a)], 5 * se) << "action " << a;
  }
}

TEST(EpsilonGreedy, RejectsBadEpsilon) {
  EXPECT_THROW(Validate(EpsilonGreedy{1.5}), std::invalid_argument);
  EXPECT_THROW(Validate(EpsilonGreedy{-0.1}), std::invalid_argument);
  EXPECT_THROW(Validate(EpsilonGreedy{NAN}), std::invalid_argument);
  math::Rng rng(1);
  EXPECT_THROW(EpsilonGreedyChoose({0.1}, Eigen::VectorXd(0), rng), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::learning
