#pragma once
/// FCL collision state of the world: one sphere per body (a disc of the plane is a sphere cut at
/// z = 0, so planar distances are exact) and boxes for the arena walls and static obstacles, with
/// a sort-and-sweep broad phase over their boxes (world_sim/sweep_and_prune.hpp) and FCL's
/// narrow phase on the proposed pairs.
///
/// The broad phase holds the boxes of spheres inflated by near_miss_margin / 2, so it proposes
/// every pair whose clearance may be below the margin; the narrow phase then runs on the true
/// shapes. The boxes are the ones FCL computes for these objects, so the broad phase proposes
/// exactly the pairs FCL's own dynamic AABB tree did. Pairs considered: robot-robot,
/// robot-obstacle, robot-wall/box (obstacles are scripted and pass through each other and
/// through walls). Moving the bodies and querying allocate nothing.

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

  /// Collisions and near misses at the current positions (broad phase + narrow phase). The
  /// reference stays valid until the next call.
  const ContactReport& Query();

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
