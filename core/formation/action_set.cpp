#include "core/formation/action_set.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarm::core::formation {

ActionSet::ActionSet(const config::ActionSetConfig& config)
    : speed_deltas_mps_(config.speed_deltas_mps), heading_deltas_rad_(config.heading_deltas_rad) {
  if (speed_deltas_mps_.empty() || heading_deltas_rad_.empty()) {
    throw std::invalid_argument("ActionSet: speed and heading delta lists must not be empty");
  }
  for (double d : speed_deltas_mps_) {
    if (!std::isfinite(d)) throw std::invalid_argument("ActionSet: speed delta not finite");
  }
  for (double d : heading_deltas_rad_) {
    if (!std::isfinite(d)) throw std::invalid_argument("ActionSet: heading delta not finite");
  }
}

int ActionSet::Size() const {
  return static_cast<int>(speed_deltas_mps_.size() * heading_deltas_rad_.size());
}

control::UnicycleCommand ActionSet::Correction(int index) const {
  if (index < 0 || index >= Size()) throw std::out_of_range("ActionSet::Correction: bad index");
  const int nh = static_cast<int>(heading_deltas_rad_.size());
  return {speed_deltas_mps_[index / nh], heading_deltas_rad_[index % nh]};
}

int ActionSet::NeutralIndex() const {
  int best = 0;
  double best_norm = std::numeric_limits<double>::infinity();
  for (int i = 0; i < Size(); ++i) {
    const control::UnicycleCommand c = Correction(i);
    const double norm = std::abs(c.v_mps) + std::abs(c.dpsi_rad);
    if (norm < best_norm) {
      best_norm = norm;
      best = i;
    }
  }
  return best;
}

}  // namespace swarm::core::formation
