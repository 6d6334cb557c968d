// The time-to-collision closed form on hand-worked cases: head-on, already touching, separating,
// passing wide, grazing, standing still.
#include "core/control/time_to_collision.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swarm::core::control {
namespace {

TEST(TimeToCollisionTest, HeadOnMeetsWhenTheGapEqualsTheReach) {
  // 2 m apart, closing at 1 m/s, reach 0.5 m: the gap is 0.5 m at t = 1.5 s.
  EXPECT_NEAR(TimeToCollision({2.0, 0.0}, {-1.0, 0.0}, 0.5), 1.5, 1e-12);
  // The same from the other side and along y.
  EXPECT_NEAR(TimeToCollision({0.0, -3.0}, {0.0, 2.0}, 1.0), 1.0, 1e-12);
}

TEST(TimeToCollisionTest, WithinReachIsNowWhenClosingAndNeverWhenSeparating) {
  EXPECT_EQ(TimeToCollision({0.3, 0.0}, {-0.1, 0.0}, 0.5), 0.0);
  EXPECT_TRUE(std::isinf(TimeToCollision({0.3, 0.0}, {0.1, 0.0}, 0.5)));
  // Within reach and keeping the distance (sliding past): not a new collision.
  EXPECT_TRUE(std::isinf(TimeToCollision({0.3, 0.0}, {0.0, 1.0}, 0.5)));
}

TEST(TimeToCollisionTest, PassingWideOrStandingNeverCollides) {
  // Miss distance 0.6 m > reach 0.5 m.
  EXPECT_TRUE(std::isinf(TimeToCollision({2.0, 0.6}, {-1.0, 0.0}, 0.5)));
  // No relative motion, out of reach.
  EXPECT_TRUE(std::isinf(TimeToCollision({2.0, 0.0}, {0.0, 0.0}, 0.5)));
  // Moving apart.
  EXPECT_TRUE(std::isinf(TimeToCollision({2.0, 0.0}, {1.0, 0.0}, 0.5)));
}

TEST(TimeToCollisionTest, AnOffsetPathEntersTheReachEarlierThanTheCentres) {
  // Lateral offset 0.3 m, reach 0.5 m: contact when the along-track gap is 0.4 m
  // (0.3^2 + 0.4^2 = 0.5^2), i.e. after 1.6 m at 1 m/s.
  EXPECT_NEAR(TimeToCollision({2.0, 0.3}, {-1.0, 0.0}, 0.5), 1.6, 1e-12);
  // Grazing: offset exactly the reach touches at the closest approach, t = 2 s.
  EXPECT_NEAR(TimeToCollision({2.0, 0.5}, {-1.0, 0.0}, 0.5), 2.0, 1e-6);
}

}  // namespace
}  // namespace swarm::core::control
