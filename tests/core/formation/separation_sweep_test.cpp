#include "core/formation/separation_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/formation/metrics.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::formation {
namespace {

WorldSnapshot RandomSnapshot(math::Rng& rng, int robots, int obstacles, double extent) {
  std::uniform_real_distribution<double> pos(-extent, extent);
  std::uniform_real_distribution<double> radius(0.05, 0.3);
  WorldSnapshot s;
  for (int i = 0; i < robots + obstacles; ++i) {
    BodyState b;
    b.id = i;
    b.kind = i < robots ? BodyKind::kRobot : BodyKind::kObstacle;
    b.p_m = {pos(rng), pos(rng)};
    b.radius_m = radius(rng);
    s.bodies.push_back(b);
  }
  return s;
}

// The same double as the all-pairs definition, tick after tick as the bodies move.
TEST(SeparationSweepTest, EqualsAllPairsMinSeparationOnRandomMovingBodies) {
  math::Rng rng = math::MakeRng(4242, {5});
  std::normal_distribution<double> step(0.0, 0.03);
  SeparationSweep sweep;
  int negative = 0;
  for (const auto& [robots, obstacles, extent] :
       {std::tuple{1, 0, 1.0}, std::tuple{1, 5, 2.0}, std::tuple{2, 0, 1.0},
        std::tuple{8, 4, 1.5}, std::tuple{64, 16, 12.0}, std::tuple{256, 64, 30.0},
        std::tuple{40, 40, 3.0}, std::tuple{30, 10, 5000.0}}) {
    WorldSnapshot s = RandomSnapshot(rng, robots, obstacles, extent);
    for (int tick = 0; tick < 25; ++tick) {
      for (BodyState& b : s.bodies) b.p_m += Eigen::Vector2d(step(rng), step(rng));
      const double expected = MinSeparation(s);
      EXPECT_EQ(sweep.MinSeparation(s), expected)
          << robots << " robots, " << obstacles << " obstacles, tick " << tick;
      negative += expected < 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(negative, 10);  // overlapping bodies were among the cases
}

TEST(SeparationSweepTest, IgnoresObstaclePairsAndHandlesASingleBody) {
  WorldSnapshot s;
  s.bodies.resize(3);
  for (int i = 0; i < 3; ++i) s.bodies[i].id = i;
  s.bodies[0].p_m = {0.0, 0.0};   // robot
  s.bodies[1].kind = BodyKind::kObstacle;
  s.bodies[1].p_m = {5.0, 0.0};
  s.bodies[2].kind = BodyKind::kObstacle;
  s.bodies[2].p_m = {5.1, 0.0};  // overlaps obstacle 1, which does not count
  SeparationSweep sweep;
  EXPECT_DOUBLE_EQ(sweep.MinSeparation(s), 5.0 - 0.2);
  s.bodies.resize(1);
  EXPECT_EQ(sweep.MinSeparation(s), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace swarm::core::formation
