#include "world_sim/sweep_and_prune.hpp"

#include <algorithm>
#include <numeric>

namespace swarm::world_sim {

const std::vector<BoxPair>& SweepAndPrune::Overlaps(std::span<const Aabb2> boxes) {
  const int n = static_cast<int>(boxes.size());
  if (static_cast<int>(order_.size()) != n) {
    order_.resize(static_cast<std::size_t>(n));
    std::iota(order_.begin(), order_.end(), 0);
  }
  // Insertion sort from the previous order: the boxes moved little since the last call.
  for (int k = 1; k < n; ++k) {
    const int moving = order_[k];
    const double key = boxes[moving].lo_x;
    int m = k;
    for (; m > 0 && boxes[order_[m - 1]].lo_x > key; --m) order_[m] = order_[m - 1];
    order_[m] = moving;
  }
  pairs_.clear();
  for (int k = 0; k < n; ++k) {
    const int a = order_[k];
    const Aabb2& box_a = boxes[a];
    // Boxes after a in the order start at or right of a's start; they overlap a along x until
    // the first one that starts beyond a's end.
    for (int m = k + 1; m < n; ++m) {
      const int b = order_[m];
      const Aabb2& box_b = boxes[b];
      if (box_b.lo_x > box_a.hi_x) break;
      if (Overlap(box_a, box_b)) pairs_.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  return pairs_;
}

}  // namespace swarm::world_sim
