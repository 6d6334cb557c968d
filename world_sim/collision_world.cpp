#include "world_sim/collision_world.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <stdexcept>

#include "world_sim/sweep_and_prune.hpp"

namespace swarm::world_sim {
namespace {

// Walls are 1 m thick boxes just outside the arena; every shape is 2 m tall around z = 0.
constexpr double kWallThickness = 1.0;
constexpr double kShapeHeight = 2.0;

enum class Category { kRobot, kObstacle, kStatic };

// One shape: its true FCL object (narrow phase) and its broad-phase reach.
struct Entry {
  int index{0};  // body id, or -1 for static shapes
  Category category{Category::kRobot};
  std::unique_ptr<fcl::CollisionObjectd> exact;
  // Half extents of the broad-phase box: the inflated sphere's radius on both axes for a body,
  // half the box size for a static shape.
  double reach_x_m{0.0};
  double reach_y_m{0.0};
};

bool ConsiderPair(const Entry& a, const Entry& b) {
  // Only pairs with a formation robot matter; obstacles are scripted.
  return a.category == Category::kRobot || b.category == Category::kRobot;
}

}  // namespace

struct CollisionWorld::Impl {
  double margin_m{0.1};
  std::vector<Entry> entries;  // bodies 0..body_count-1, then static shapes
  std::vector<Aabb2> boxes;    // broad-phase boxes, parallel to entries
  int body_count{0};
  int static_count{0};
  SweepAndPrune broad_phase;
  ContactReport report;

  void AddShape(const std::shared_ptr<fcl::CollisionGeometryd>& shape, const Eigen::Vector2d& center,
                int index, Category category, double reach_x_m, double reach_y_m) {
    Entry e;
    e.index = index;
    e.category = category;
    e.exact = std::make_unique<fcl::CollisionObjectd>(shape);
    e.reach_x_m = reach_x_m;
    e.reach_y_m = reach_y_m;
    entries.push_back(std::move(e));
    boxes.emplace_back();
    Place(entries.size() - 1, center);
  }

  // The same box FCL computes for an unrotated object: its local box (+-reach) moved to center.
  void Place(std::size_t k, const Eigen::Vector2d& center) {
    Entry& e = entries[k];
    e.exact->setTranslation(fcl::Vector3d(center.x(), center.y(), 0.0));
    boxes[k] = {-e.reach_x_m + center.x(), -e.reach_y_m + center.y(), e.reach_x_m + center.x(),
                e.reach_y_m + center.y()};
  }

  // Narrow phase on the true shapes of a broad-phase pair.
  void Check(const Entry& a, const Entry& b) {
    if (!ConsiderPair(a, b)) return;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    if (fcl::collide(a.exact.get(), b.exact.get(), request, result) > 0) {
      if (a.category == Category::kRobot) report.collided[a.index] = true;
      if (b.category == Category::kRobot) report.collided[b.index] = true;
      return;
    }
    if (a.category == Category::kStatic || b.category == Category::kStatic) return;
    fcl::DistanceRequestd dreq;
    fcl::DistanceResultd dres;
    const double clearance = fcl::distance(a.exact.get(), b.exact.get(), dreq, dres);
    if (clearance < margin_m) ++report.near_misses;
  }
};

CollisionWorld::CollisionWorld(const std::vector<CollisionBody>& bodies,
                               const core::config::ArenaConfig& arena,
                               const std::vector<core::config::StaticBoxConfig>& static_boxes,
                               double near_miss_margin_m)
    : impl_(std::make_unique<Impl>()) {
  if (!(near_miss_margin_m > 0.0)) {
    throw std::invalid_argument("CollisionWorld: near_miss_margin_m must be > 0");
  }
  Impl& m = *impl_;
  m.margin_m = near_miss_margin_m;
  m.body_count = static_cast<int>(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (!(bodies[i].radius_m > 0.0)) throw std::invalid_argument("CollisionWorld: radius <= 0");
    // Broad phase: the sphere inflated by half the margin, so every pair whose clearance may be
    // below the margin is proposed.
    const double reach = bodies[i].radius_m + 0.5 * near_miss_margin_m;
    m.AddShape(std::make_shared<fcl::Sphered>(bodies[i].radius_m), Eigen::Vector2d::Zero(),
               static_cast<int>(i), bodies[i].is_robot ? Category::kRobot : Category::kObstacle,
               reach, reach);
  }
  auto add_box = [&m](const Eigen::Vector2d& center, const Eigen::Vector2d& size) {
    m.AddShape(std::make_shared<fcl::Boxd>(size.x(), size.y(), kShapeHeight), center, -1,
               Category::kStatic, 0.5 * size.x(), 0.5 * size.y());
    ++m.static_count;
  };
  if (arena.walls) {
    const double hw = 0.5 * arena.width_m;
    const double hh = 0.5 * arena.height_m;
    const double t = kWallThickness;
    add_box({hw + 0.5 * t, 0.0}, {t, arena.height_m + 2.0 * t});
    add_box({-hw - 0.5 * t, 0.0}, {t, arena.height_m + 2.0 * t});
    add_box({0.0, hh + 0.5 * t}, {arena.width_m, t});
    add_box({0.0, -hh - 0.5 * t}, {arena.width_m, t});
  }
  for (const core::config::StaticBoxConfig& b : static_boxes) add_box(b.center_m, b.size_m);
  m.report.collided.assign(bodies.size(), false);
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::SetPositions(const std::vector<Eigen::Vector2d>& positions) {
  Impl& m = *impl_;
  if (static_cast<int>(positions.size()) != m.body_count) {
    throw std::invalid_argument("CollisionWorld::SetPositions: wrong number of positions");
  }
  for (int i = 0; i < m.body_count; ++i) m.Place(static_cast<std::size_t>(i), positions[i]);
}

const ContactReport& CollisionWorld::Query() {
  Impl& m = *impl_;
  std::fill(m.report.collided.begin(), m.report.collided.end(), false);
  m.report.near_misses = 0;
  for (const BoxPair& p : m.broad_phase.Overlaps(m.boxes)) {
    m.Check(m.entries[static_cast<std::size_t>(p.first)], m.entries[static_cast<std::size_t>(p.second)]);
  }
  return m.report;
}

double CollisionWorld::Distance(int a, int b) const {
  if (a < 0 || b < 0 || a >= impl_->body_count || b >= impl_->body_count) {
    throw std::out_of_range("CollisionWorld::Distance: bad body index");
  }
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  const double d = fcl::distance(impl_->entries[a].exact.get(), impl_->entries[b].exact.get(),
                                 request, result);
  return d < 0.0 ? 0.0 : d;
}

bool CollisionWorld::Collide(int a, int b) const {
  if (a < 0 || b < 0 || a >= impl_->body_count || b >= impl_->body_count) {
    throw std::out_of_range("CollisionWorld::Collide: bad body index");
  }
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(impl_->entries[a].exact.get(), impl_->entries[b].exact.get(), request,
                      result) > 0;
}

int CollisionWorld::StaticShapeCount() const { return impl_->static_count; }

}  // namespace swarm::world_sim
