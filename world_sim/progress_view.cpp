#include "world_sim/progress_view.hpp"

namespace swarm::world_sim {

void ProgressViewRobots(const core::formation::WorldSnapshot& snapshot,
                        std::span<const int> unresponsive, std::vector<int>* out) {
  out->clear();
  // Both lists ascend: one merge pass.
  auto flagged = unresponsive.begin();
  for (const core::formation::RobotStatus& r : snapshot.robots) {
    while (flagged != unresponsive.end() && *flagged < r.id) ++flagged;
    const bool marked = flagged != unresponsive.end() && *flagged == r.id;
    if (r.held || marked) out->push_back(r.id);
  }
}

}  // namespace swarm::world_sim
