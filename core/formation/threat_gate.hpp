#pragma once
/// The threat gate of the learned policy (docs/results/formation.md, "Stage 3"): the learned
/// correction of Eq. 14 is applied only while some body threatens the robot; otherwise the robot
/// takes the zero correction and drives the consensus command, which keeps the formation.
///
/// A body j threatens robot i when, both keeping their current velocities, the surface clearance
/// between them comes below margin_m at some time in [0, horizon_s]: with d = p_j - p_i [m] and
/// w = v_j - v_i [m/s] (world frame), t* = argmin_t ||d + w t|| clipped to [0, horizon_s] and
///   clearance(t*) = ||d + w t*|| - r_i - r_j < margin_m.
/// This is the observation's closest-approach pair (t_cpa, c_cpa; core/formation/observation.hpp)
/// with the gate's own horizon, taken over every other body (robots and obstacles), not only the
/// nearest k. A body already within the margin is a threat at t* = 0 whatever its motion.
/// With moving_only a standing body (speed exactly 0) is a threat only once within the margin.
/// With hold_s > 0 the gate stays open for hold_s after the last tick with a threat (hysteresis:
/// a dodge that has just cleared the margin is not handed back to consensus at once).

#include "core/config/learning_config.hpp"
#include "core/formation/types.hpp"

namespace swarm::core::formation {

/// Clearance [m] between `robot` and `other` at their closest approach within [0, horizon_s]
/// (negative: they overlap then).
double ClosestApproachClearance(const BodyState& robot, const BodyState& other, double horizon_s);

/// True if some body of `snapshot` other than robot `robot_id` is a threat to it (file comment).
/// Throws std::invalid_argument if robot_id is not a body of the snapshot.
bool AnyThreat(const config::ThreatGateConfig& gate, const WorldSnapshot& snapshot, int robot_id);

/// The gate of one robot over the ticks of its episodes (the hold needs the last threat's tick).
class ThreatGate {
 public:
  /// dt_s: the scenario's tick length [s], > 0 (std::invalid_argument otherwise).
  ThreatGate(const config::ThreatGateConfig& config, double dt_s);
  /// Whether the learned correction applies at this snapshot: always if the gate is disabled,
  /// else if some body is a threat now or was at a tick of this episode within hold_s.
  bool Open(const WorldSnapshot& snapshot, int robot_id);

 private:
  config::ThreatGateConfig config_;
  int hold_ticks_;
  int episode_{-1};
  int last_threat_tick_{0};
  bool any_threat_{false};
};

}  // namespace swarm::core::formation
