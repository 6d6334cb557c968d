// The weight average of networks: the element-wise mean on a hand-worked case, and refusals.
#include "core/math/param_average.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swarm::core::math {
namespace {

MlpParams Net(std::vector<float> values) { return {{1, 1}, std::move(values)}; }

TEST(ParamAverageTest, IsTheElementWiseMean) {
  // A 1 -> 1 network has a weight and a bias.
  const MlpParams mean = AverageParams({Net({1.0f, -2.0f}), Net({2.0f, 4.0f}), Net({6.0f, 1.0f})});
  EXPECT_EQ(mean.layer_sizes, (std::vector<int>{1, 1}));
  EXPECT_EQ(mean.values, (std::vector<float>{3.0f, 1.0f}));
  // One network is its own average.
  EXPECT_EQ(AverageParams({Net({0.1f, 0.7f})}).values, (std::vector<float>{0.1f, 0.7f}));
}

TEST(ParamAverageTest, SumsInDoubleAndRoundsOnce) {
  // 1e8 + 1 + (-1e8) in float loses the 1; the mean of the three is 1/3.
  const MlpParams mean = AverageParams({Net({1e8f, 0.0f}), Net({1.0f, 0.0f}), Net({-1e8f, 0.0f})});
  EXPECT_EQ(mean.values[0], static_cast<float>(1.0 / 3.0));
}

TEST(ParamAverageTest, RefusesNoNetworksAndDifferentShapes) {
  EXPECT_THROW(AverageParams({}), std::invalid_argument);
  EXPECT_THROW(AverageParams({Net({1.0f, 2.0f}), MlpParams{{1, 2}, {1.0f, 2.0f, 3.0f, 4.0f}}}),
               std::invalid_argument);
  EXPECT_THROW(AverageParams({Net({1.0f, 2.0f}), Net({1.0f})}), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::math
