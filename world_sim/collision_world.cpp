#include "world_sim/collision_world.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <stdexcept>

namespace swarm::world_sim {
namespace {

// Walls are 1 m thick boxes just outside the arena; every shape is 2 m tall around z = 0.
constexpr double kWallThickness = 1.0;
constexpr double kShapeHeight = 2.0;

enum class Category { kRobot, kObstacle, kStatic };

// What a broad-phase object stands for; its user data points here.
struct Entry {
  int index{0};  // body id, or -1 for static shapes
  Category category{Category::kRobot};
  fcl::CollisionObjectd* exact{nullptr};
};

}  // namespace

struct CollisionWorld::Impl {
  double margin_m{0.1};
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> exact;     // true shapes
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> inflated;  // broad-phase shapes
  std::vector<Entry> entries;                                    // parallel to inflated
  int body_count{0};
  int static_count{0};
  fcl::DynamicAABBTreeCollisionManagerd manager;
  ContactReport report;

  void AddShape(const std::shared_ptr<fcl::CollisionGeometryd>& exact_shape,
                const std::shared_ptr<fcl::CollisionGeometryd>& broad_shape,
                const Eigen::Vector2d& center, int index, Category category) {
    const fcl::Vector3d t(center.x(), center.y(), 0.0);
    exact.push_back(std::make_unique<fcl::CollisionObjectd>(exact_shape));
    exact.back()->setTranslation(t);
    exact.back()->computeAABB();
    inflated.push_back(std::make_unique<fcl::CollisionObjectd>(broad_shape));
    inflated.back()->setTranslation(t);
    inflated.back()->computeAABB();
    entries.push_back({index, category, exact.back().get()});
  }
};

namespace {

bool ConsiderPair(const Entry& a, const Entry& b) {
  // Only pairs with a formation robot matter; obstacles are scripted.
  return a.category == Category::kRobot || b.category == Category::kRobot;
}

struct QueryData {
  double margin_m;
  ContactReport* report;
};

bool QueryCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) {
  auto* data = static_cast<QueryData*>(cdata);
  const Entry& a = *static_cast<const Entry*>(o1->getUserData());
  const Entry& b = *static_cast<const Entry*>(o2->getUserData());
  if (!ConsiderPair(a, b)) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  if (fcl::collide(a.exact, b.exact, request, result) > 0) {
    if (a.category == Category::kRobot) data->report->collided[a.index] = true;
    if (b.category == Category::kRobot) data->report->collided[b.index] = true;
    return false;
  }
  if (a.category == Category::kStatic || b.category == Category::kStatic) return false;
  fcl::DistanceRequestd dreq;
  fcl::DistanceResultd dres;
  const double clearance = fcl::distance(a.exact, b.exact, dreq, dres);
  if (clearance < data->margin_m) ++data->report->near_misses;
  return false;  // never stop early: every pair counts
}

}  // namespace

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
  const std::size_t shapes = bodies.size() + 4 + static_boxes.size();
  // Entries are referenced by pointer from FCL objects: reserve so they never move.
  m.exact.reserve(shapes);
  m.inflated.reserve(shapes);
  m.entries.reserve(shapes);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (!(bodies[i].radius_m > 0.0)) throw std::invalid_argument("CollisionWorld: radius <= 0");
    m.AddShape(std::make_shared<fcl::Sphered>(bodies[i].radius_m),
               std::make_shared<fcl::Sphered>(bodies[i].radius_m + 0.5 * near_miss_margin_m),
               Eigen::Vector2d::Zero(), static_cast<int>(i),
               bodies[i].is_robot ? Category::kRobot : Category::kObstacle);
  }
  auto add_box = [&m](const Eigen::Vector2d& center, const Eigen::Vector2d& size) {
    auto box = std::make_shared<fcl::Boxd>(size.x(), size.y(), kShapeHeight);
    m.AddShape(box, box, center, -1, Category::kStatic);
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
  std::vector<fcl::CollisionObjectd*> objects;
  for (std::size_t i = 0; i < m.inflated.size(); ++i) {
    m.inflated[i]->setUserData(&m.entries[i]);
    objects.push_back(m.inflated[i].get());
  }
  m.manager.registerObjects(objects);
  m.manager.setup();
  m.report.collided.assign(bodies.size(), false);
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::SetPositions(const std::vector<Eigen::Vector2d>& positions) {
  Impl& m = *impl_;
  if (static_cast<int>(positions.size()) != m.body_count) {
    throw std::invalid_argument("CollisionWorld::SetPositions: wrong number of positions");
  }
  for (int i = 0; i < m.body_count; ++i) {
    const fcl::Vector3d t(positions[i].x(), positions[i].y(), 0.0);
    m.exact[i]->setTranslation(t);
    m.exact[i]->computeAABB();
    m.inflated[i]->setTranslation(t);
    m.inflated[i]->computeAABB();
  }
  m.manager.update();
}

ContactReport CollisionWorld::Query() {
  Impl& m = *impl_;
  m.report.collided.assign(m.body_count, false);
  m.report.near_misses = 0;
  QueryData data{m.margin_m, &m.report};
  m.manager.collide(&data, QueryCallback);
  return m.report;
}

double CollisionWorld::Distance(int a, int b) const {
  if (a < 0 || b < 0 || a >= impl_->body_count || b >= impl_->body_count) {
    throw std::out_of_range("CollisionWorld::Distance: bad body index");
  }
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  const double d = fcl::distance(impl_->exact[a].get(), impl_->exact[b].get(), request, result);
  return d < 0.0 ? 0.0 : d;
}

bool CollisionWorld::Collide(int a, int b) const {
  if (a < 0 || b < 0 || a >= impl_->body_count || b >= impl_->body_count) {
    throw std::out_of_range("CollisionWorld::Collide: bad body index");
  }
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(impl_->exact[a].get(), impl_->exact[b].get(), request, result) > 0;
}

int CollisionWorld::StaticShapeCount() const { return impl_->static_count; }

}  // namespace swarm::world_sim
