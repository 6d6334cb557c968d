#pragma once
/// The discrete action set of the learned policy (paper VII-D): every pair (speed delta, heading
/// delta) is an action a = [dv, dpsi], the correction added to the consensus command (Eq. 14).

#include <vector>

#include "core/config/scenario_config.hpp"
#include "core/control/unicycle.hpp"

namespace swarm::core::formation {

class ActionSet {
 public:
  /// Throws std::invalid_argument if either list is empty or not finite.
  explicit ActionSet(const config::ActionSetConfig& config);
  /// |speed deltas| * |heading deltas|.
  int Size() const;
  /// The correction [dv, dpsi] of action `index` = iv * |heading deltas| + ipsi; throws
  /// std::out_of_range for a bad index.
  control::UnicycleCommand Correction(int index) const;
  /// Index of the action closest to [0, 0] (the "no correction" action).
  int NeutralIndex() const;

 private:
  std::vector<double> speed_deltas_mps_;
  std::vector<double> heading_deltas_rad_;
};

}  // namespace swarm::core::formation
