#include "world_sim/sweep_and_prune.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "core/math/rng.hpp"

namespace swarm::world_sim {
namespace {

using PairList = std::vector<std::pair<int, int>>;

PairList Sorted(const std::vector<BoxPair>& pairs) {
  PairList out;
  for (const BoxPair& p : pairs) {
    EXPECT_LT(p.first, p.second);
    out.emplace_back(p.first, p.second);
  }
  std::sort(out.begin(), out.end());
  return out;
}

PairList BruteForce(const std::vector<Aabb2>& boxes) {
  PairList out;
  for (int a = 0; a < static_cast<int>(boxes.size()); ++a) {
    for (int b = a + 1; b < static_cast<int>(boxes.size()); ++b) {
      if (Overlap(boxes[a], boxes[b])) out.emplace_back(a, b);
    }
  }
  return out;
}

Aabb2 Around(double x, double y, double hx, double hy) { return {x - hx, y - hy, x + hx, y + hy}; }

TEST(SweepAndPruneTest, RandomMovingBoxesGiveExactlyTheBruteForcePairs) {
  core::math::Rng rng = core::math::MakeRng(2026, {9});
  std::uniform_real_distribution<double> pos(-5.0, 5.0);
  std::uniform_real_distribution<double> half(0.01, 0.4);
  std::normal_distribution<double> step(0.0, 0.05);
  SweepAndPrune sap;
  std::size_t pairs_seen = 0;
  for (int n : {0, 1, 2, 7, 60, 300}) {
    std::vector<Eigen::Vector2d> centre(static_cast<std::size_t>(n));
    std::vector<Eigen::Vector2d> reach(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      centre[i] = {pos(rng), pos(rng)};
      reach[i] = {half(rng), half(rng)};
    }
    // Two long thin boxes, like the arena walls.
    if (n > 2) reach[0] = {6.0, 0.5};
    if (n > 2) reach[1] = {0.5, 6.0};
    for (int tick = 0; tick < 40; ++tick) {
      std::vector<Aabb2> boxes;
      for (int i = 0; i < n; ++i) {
        // Small moves most ticks (the sort's usual case), a full reshuffle every tenth.
        centre[i] += tick % 10 == 9 ? Eigen::Vector2d(pos(rng), pos(rng)) - centre[i]
                                    : Eigen::Vector2d(step(rng), step(rng));
        boxes.push_back(Around(centre[i].x(), centre[i].y(), reach[i].x(), reach[i].y()));
      }
      const PairList expected = BruteForce(boxes);
      EXPECT_EQ(Sorted(sap.Overlaps(boxes)), expected) << "n " << n << " tick " << tick;
      pairs_seen += expected.size();
    }
  }
  EXPECT_GT(pairs_seen, 1000u);  // the layouts were crowded enough to test something
}

TEST(SweepAndPruneTest, TouchingBoxesOverlapAsInFcl) {
  SweepAndPrune sap;
  const std::vector<Aabb2> boxes{{0.0, 0.0, 1.0, 1.0},   // 0
                                 {1.0, 0.0, 2.0, 1.0},   // 1: shares an edge with 0
                                 {2.0, 1.0, 3.0, 2.0},   // 2: shares a corner with 1
                                 {3.5, 0.0, 4.0, 1.0}};  // 3: apart
  EXPECT_EQ(Sorted(sap.Overlaps(boxes)), (PairList{{0, 1}, {1, 2}}));
}

// The broad phase proposes the pairs FCL's dynamic AABB tree proposes, over the boxes FCL itself
// computes for inflated spheres and walls (what world_sim/collision_world.cpp relies on).
TEST(SweepAndPruneTest, ProposesThePairsOfFclsDynamicAabbTree) {
  core::math::Rng rng = core::math::MakeRng(77, {3});
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::uniform_real_distribution<double> radius(0.05, 0.25);
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  for (int i = 0; i < 150; ++i) {
    objects.push_back(
        std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(radius(rng))));
  }
  objects.push_back(std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(6.0, 1.0, 2.0)));
  objects.back()->setTranslation(fcl::Vector3d(0.0, 3.5, 0.0));
  objects.push_back(std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(1.0, 8.0, 2.0)));
  objects.back()->setTranslation(fcl::Vector3d(-3.5, 0.0, 0.0));
  std::vector<int> index(objects.size());
  std::vector<fcl::CollisionObjectd*> raw;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    index[i] = static_cast<int>(i);
    objects[i]->setUserData(&index[i]);
    raw.push_back(objects[i].get());
  }
  fcl::DynamicAABBTreeCollisionManagerd manager;
  manager.registerObjects(raw);
  manager.setup();
  SweepAndPrune sap;
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<Aabb2> boxes;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (i < 150) objects[i]->setTranslation(fcl::Vector3d(pos(rng), pos(rng), 0.0));
      objects[i]->computeAABB();
      const fcl::AABBd& b = objects[i]->getAABB();
      boxes.push_back({b.min_.x(), b.min_.y(), b.max_.x(), b.max_.y()});
    }
    manager.update();
    PairList fcl_pairs;
    auto collect = [](fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
      const int a = *static_cast<int*>(o1->getUserData());
      const int b = *static_cast<int*>(o2->getUserData());
      static_cast<PairList*>(data)->emplace_back(std::min(a, b), std::max(a, b));
      return false;
    };
    manager.collide(&fcl_pairs, collect);
    std::sort(fcl_pairs.begin(), fcl_pairs.end());
    EXPECT_GT(fcl_pairs.size(), 20u);
    EXPECT_EQ(Sorted(sap.Overlaps(boxes)), fcl_pairs) << "trial " << trial;
  }
}

}  // namespace
}  // namespace swarm::world_sim
