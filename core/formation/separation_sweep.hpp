#pragma once
/// MinSeparation (metrics.hpp) without visiting every pair: the bodies are kept sorted by x
/// (insertion sort from the previous call's order, close to linear when bodies move a little per
/// snapshot) and each body is compared only with the bodies after it whose x distance can still
/// beat the best clearance found so far. The pairs and the arithmetic are those of MinSeparation
/// (robot-robot pairs with the lower id first, robot-obstacle pairs with the robot first, both
/// through DiscClearance), so the result is the same double.

#include <vector>

#include "core/formation/types.hpp"

namespace swarm::core::formation {

class SeparationSweep {
 public:
  /// MinSeparation(snapshot): smallest disc clearance [m] between a formation robot and any other
  /// body; +infinity if there is only one body. Allocates only when the body count changes.
  double MinSeparation(const WorldSnapshot& snapshot);

 private:
  std::vector<int> order_;  ///< body indices by ascending x
};

}  // namespace swarm::core::formation
