#include "world_sim/collision_world.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/formation/reward.hpp"
#include "core/math/rng.hpp"

namespace swarm::world_sim {
namespace {

TEST(CollisionWorldTest, DistanceAndCollisionAgreeWithDiscFormulas) {
  core::math::Rng rng = core::math::MakeRng(42, {7});
  std::uniform_real_distribution<double> pos(-1.0, 1.0);
  std::uniform_real_distribution<double> rad(0.05, 0.3);
  std::vector<CollisionBody> bodies;
  for (int i = 0; i < 12; ++i) bodies.push_back({rad(rng), i < 8});
  CollisionWorld world(bodies, {10.0, 10.0, false}, {}, 0.1);
  int overlaps = 0;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector2d> p;
    for (std::size_t i = 0; i < bodies.size(); ++i) p.push_back({pos(rng), pos(rng)});
    world.SetPositions(p);
    const ContactReport report = world.Query();
    std::vector<bool> expected(bodies.size(), false);
    int near = 0;
    for (std::size_t a = 0; a < bodies.size(); ++a) {
      for (std::size_t b = a + 1; b < bodies.size(); ++b) {
        const double clearance =
            core::formation::DiscClearance(p[a], bodies[a].radius_m, p[b], bodies[b].radius_m);
        const bool overlap =
            core::formation::DiscsOverlap(p[a], bodies[a].radius_m, p[b], bodies[b].radius_m);
        EXPECT_EQ(world.Collide(static_cast<int>(a), static_cast<int>(b)), overlap);
        if (!overlap) {
          EXPECT_NEAR(world.Distance(static_cast<int>(a), static_cast<int>(b)), clearance, 1e-6);
        }
        overlaps += overlap ? 1 : 0;
        if (!bodies[a].is_robot && !bodies[b].is_robot) continue;  // obstacles ignore each other
        if (overlap) {
          if (bodies[a].is_robot) expected[a] = true;
          if (bodies[b].is_robot) expected[b] = true;
        } else if (clearance < 0.1) {
          ++near;
        }
      }
    }
    EXPECT_EQ(report.collided, expected) << "trial " << trial;
    EXPECT_EQ(report.near_misses, near) << "trial " << trial;
  }
  EXPECT_GT(overlaps, 20);  // the random layouts did exercise collisions
}

TEST(CollisionWorldTest, WallsAndBoxesCollideWithRobotsOnly) {
  const std::vector<CollisionBody> bodies{{0.1, true}, {0.1, false}};
  CollisionWorld world(bodies, {4.0, 4.0, true}, {{{1.0, 1.0}, {0.4, 0.4}}}, 0.1);
  EXPECT_EQ(world.StaticShapeCount(), 5);
  world.SetPositions({{1.95, 0.0}, {-1.95, 0.0}});  // both poke through a wall
  ContactReport r = world.Query();
  EXPECT_TRUE(r.collided[0]);
  EXPECT_FALSE(r.collided[1]);
  world.SetPositions({{1.85, 0.0}, {0.0, 0.0}});  // 0.05 m clear of the wall
  r = world.Query();
  EXPECT_FALSE(r.collided[0]);
  world.SetPositions({{1.0, 0.75}, {0.0, 0.0}});  // touches the box (top edge at 1.2 - 0.4 = 0.8)
  EXPECT_TRUE(world.Query().collided[0]);
  world.SetPositions({{1.0, 0.65}, {0.0, 0.0}});
  EXPECT_FALSE(world.Query().collided[0]);
}

}  // namespace
}  // namespace swarm::world_sim
