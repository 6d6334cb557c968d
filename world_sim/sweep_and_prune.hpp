#pragma once
/// Broad phase of the collision world: sort and sweep along x over axis-aligned boxes of the
/// plane. Overlaps() returns every pair of boxes whose closed x and y intervals both intersect
/// (the test FCL's AABB::overlap applies, so it proposes the same pairs as FCL's dynamic AABB
/// tree would over the same boxes). The order of the boxes along x is kept between calls and
/// re-sorted by insertion, which is close to linear when bodies move a little per tick; after
/// the first calls at a given box count nothing is allocated.

#include <span>
#include <vector>

namespace swarm::world_sim {

/// Axis-aligned box of the plane [m]: lo <= hi on each axis.
struct Aabb2 {
  double lo_x{0.0};
  double lo_y{0.0};
  double hi_x{0.0};
  double hi_y{0.0};
};

/// Indices of two overlapping boxes, first < second.
struct BoxPair {
  int first{0};
  int second{0};
};

/// Closed-interval overlap on both axes, written as FCL's AABB::overlap (no min above the other
/// max on any axis).
inline bool Overlap(const Aabb2& a, const Aabb2& b) {
  return !(a.lo_x > b.hi_x) && !(a.lo_y > b.hi_y) && !(a.hi_x < b.lo_x) && !(a.hi_y < b.lo_y);
}

class SweepAndPrune {
 public:
  /// Every overlapping pair of `boxes` (indices into boxes), each once, first < second, in no
  /// particular order. The reference stays valid until the next call.
  const std::vector<BoxPair>& Overlaps(std::span<const Aabb2> boxes);

 private:
  std::vector<int> order_;  ///< box indices by ascending lo_x
  std::vector<BoxPair> pairs_;
};

}  // namespace swarm::world_sim
