#include "core/math/lr_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm::core::math {
namespace {

TEST(LrSchedule, ConstantIsConstant) {
  const LrSchedule s = ConstantLr{0.05};
  for (std::int64_t t : {0, 1, 1000000}) EXPECT_DOUBLE_EQ(LearningRate(s, t), 0.05);
}

TEST(LrSchedule, InverseTimeDecayMatchesFormula) {
  const LrSchedule s = InverseTimeDecayLr{0.1, 0.5, 2.0};
  for (std::int64_t t : {0, 1, 7, 100}) {
    EXPECT_DOUBLE_EQ(LearningRate(s, t), 0.1 / (1.0 + 0.5 * static_cast<double>(t) / 2.0));
  }
}

TEST(LrSchedule, LinearDecayInterpolatesThenHolds) {
  const LrSchedule s = LinearDecayLr{1e-3, 1e-5, 100};
  EXPECT_DOUBLE_EQ(LearningRate(s, 0), 1e-3);
  EXPECT_NEAR(LearningRate(s, 25), 1e-3 + 0.25 * (1e-5 - 1e-3), 1e-18);
  EXPECT_NEAR(LearningRate(s, 100), 1e-5, 1e-18);
  EXPECT_NEAR(LearningRate(s, 5000), 1e-5, 1e-18);
}

TEST(LrSchedule, ExponentialDecayIsGeometricThenHolds) {
  const LrSchedule s = ExponentialDecayLr{1e-3, 1e-5, 1000};
  EXPECT_DOUBLE_EQ(LearningRate(s, 0), 1e-3);
  EXPECT_NEAR(LearningRate(s, 500), 1e-4, 1e-16);  // halfway in log space
  EXPECT_NEAR(LearningRate(s, 1000), 1e-5, 1e-18);
  EXPECT_NEAR(LearningRate(s, 99999), 1e-5, 1e-18);
  // Constant ratio between equally spaced steps.
  EXPECT_NEAR(LearningRate(s, 300) / LearningRate(s, 200),
              LearningRate(s, 800) / LearningRate(s, 700), 1e-12);
}

TEST(LrSchedule, ValidateRejectsBadSchedules) {
  EXPECT_NO_THROW(Validate(ConstantLr{}));
  EXPECT_NO_THROW(Validate(LinearDecayLr{1e-3, 0.0, 10}));
  EXPECT_THROW(Validate(ConstantLr{0.0}), std::invalid_argument);
  EXPECT_THROW(Validate(InverseTimeDecayLr{0.1, -1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(Validate(InverseTimeDecayLr{0.1, 0.5, 0.0}), std::invalid_argument);
  EXPECT_THROW(Validate(LinearDecayLr{1e-3, 1e-5, 0}), std::invalid_argument);
  EXPECT_THROW(Validate(ExponentialDecayLr{1e-3, 0.0, 10}), std::invalid_argument);
  EXPECT_THROW(Validate(ExponentialDecayLr{std::nan(""), 1e-5, 10}), std::invalid_argument);
  EXPECT_THROW(LearningRate(ConstantLr{}, -1), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::math
