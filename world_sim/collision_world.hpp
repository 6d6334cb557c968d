#pragma once
/// FCL collision state of the world: one sphere per body (a disc of the plane is a sphere cut at
/// z = 0, so planar distances are exact), boxes for the arena walls and static obstacles, and a
/// dynamic AABB tree broad phase over them.
///
/// The broad phase holds spheres inflated by near_miss_margin / 2, so it proposes every pair
/// whose clearance may be below the margin; the narrow phase then runs on the true shapes. Pairs
/// considered: robot-robot, robot-obstacle, robot-wall/box (obstacles are scripted and pass through
/// each other and through walls).

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/config/scenario_config.hpp"

namespace swarm::world_sim {

struct CollisionBody {
  double radius_m{0.1};
  bool is_robot{true};  ///< formation robot (else dynamic obstacle)
};

/// Result of one query.
struct ContactReport {
  std::vector<bool> collided;  ///< per body; true for a robot that overlaps anything
  int near_misses{0};          ///< robot-body pairs with 0 <= clearance < near_miss_margin
};

class CollisionWorld {
 public:
  /// Bodies are indexed 0..bodies.size()-1 (= body ids). Walls come from arena (if enabled),
  /// boxes from static_boxes. near_miss_margin_m > 0.
  CollisionWorld(const std::vector<CollisionBody>& bodies, const core::config::ArenaConfig& arena,
                 const std::vector<core::config::StaticBoxConfig>& static_boxes,
                 double near_miss_margin_m);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Moves every body to positions[i] [m] (positions.size() == body count).
  void SetPositions(const std::vector<Eigen::Vector2d>& positions);

  /// Collisions and near misses at the current positions (broad phase + narrow phase).
  ContactReport Query();

  /// FCL narrow-phase distance between the true shapes of bodies a and b [m] (>= 0, 0 when they
  /// touch or overlap), and whether they collide.
  double Distance(int a, int b) const;
  bool Collide(int a, int b) const;

  /// Number of wall and box shapes.
  int StaticShapeCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::world_sim
