#include "core/formation/separation_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/formation/reward.hpp"

namespace swarm::core::formation {

namespace {

// DiscClearance with the argument order MinSeparation uses: the lower robot index first for two
// robots, else the robot first (the subtraction of the radii does not commute in rounding).
double PairClearance(const WorldSnapshot& s, int i, int j) {
  const BodyState& a = s.bodies[static_cast<std::size_t>(i)];
  const BodyState& b = s.bodies[static_cast<std::size_t>(j)];
  const bool a_first = a.kind == BodyKind::kRobot && (b.kind != BodyKind::kRobot || i < j);
  return a_first ? DiscClearance(a.p_m, a.radius_m, b.p_m, b.radius_m)
                 : DiscClearance(b.p_m, b.radius_m, a.p_m, a.radius_m);
}

}  // namespace

double SeparationSweep::MinSeparation(const WorldSnapshot& snapshot) {
  const std::vector<BodyState>& bodies = snapshot.bodies;
  const int n = static_cast<int>(bodies.size());
  if (static_cast<int>(order_.size()) != n) {
    order_.resize(static_cast<std::size_t>(n));
    std::iota(order_.begin(), order_.end(), 0);
  }
  auto x_of = [&bodies](int i) { return bodies[static_cast<std::size_t>(i)].p_m.x(); };
  for (int k = 1; k < n; ++k) {
    const int moving = order_[k];
    const double key = x_of(moving);
    int m = k;
    for (; m > 0 && x_of(order_[m - 1]) > key; --m) order_[m] = order_[m - 1];
    order_[m] = moving;
  }
  double r_max = 0.0;
  double extent = 0.0;
  for (const BodyState& b : bodies) {
    r_max = std::max(r_max, b.radius_m);
    extent = std::max({extent, std::abs(b.p_m.x()), std::abs(b.p_m.y())});
  }
  // A pair is skipped only if its clearance bound exceeds the best by far more than the rounding
  // of either (a few ulp of the coordinates), so a skipped pair can never be the minimum.
  const double slack = 1e-9 * (1.0 + extent);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    const int i = order_[k];
    const BodyState& a = bodies[static_cast<std::size_t>(i)];
    for (int m = k + 1; m < n; ++m) {
      const int j = order_[m];
      const BodyState& b = bodies[static_cast<std::size_t>(j)];
      // This body and every later one are at least dx to the right: clearance >= dx - r_a - r_max.
      if (b.p_m.x() - a.p_m.x() - a.radius_m - r_max > best + slack) break;
      if (a.kind != BodyKind::kRobot && b.kind != BodyKind::kRobot) continue;
      // Likewise the y gap alone: clearance >= |dy| - r_a - r_b.
      if (std::abs(b.p_m.y() - a.p_m.y()) - a.radius_m - b.radius_m > best + slack) continue;
      best = std::min(best, PairClearance(snapshot, i, j));
    }
  }
  return best;
}

}  // namespace swarm::core::formation
