#include "orchestrator/live_view_feed.hpp"

#include <utility>

namespace swarm::orchestrator {

void LiveFeed::Offer(const core::formation::WorldSnapshot& snapshot) {
  const auto now = std::chrono::steady_clock::now();
  const bool ends = snapshot.end != core::formation::EpisodeEnd::kNone;
  if (!ends && now - last_kept_ < kMinPeriod) return;
  last_kept_ = now;
  spare_.episode = snapshot.episode;
  spare_.tick = snapshot.tick;
  spare_.end = snapshot.end;
  spare_.policy_version = snapshot.policy_version;
  spare_.bodies.resize(3 * snapshot.bodies.size());
  spare_.kinds.resize(snapshot.bodies.size());
  for (std::size_t i = 0; i < snapshot.bodies.size(); ++i) {
    const core::formation::BodyState& b = snapshot.bodies[i];
    spare_.bodies[3 * i] = b.p_m.x();
    spare_.bodies[3 * i + 1] = b.p_m.y();
    spare_.bodies[3 * i + 2] = b.heading_rad;
    spare_.kinds[i] = b.kind;
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!latest_) latest_.emplace();
  std::swap(*latest_, spare_);
}

std::optional<LiveFrame> LiveFeed::Latest() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

}  // namespace swarm::orchestrator
