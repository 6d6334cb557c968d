#pragma once
/// Learning-rate schedules: a closed set of variants (STYLE.md principle 10), evaluated by
/// LearningRate(schedule, t) at optimiser step t = 0, 1, 2, ...

#include <cstdint>
#include <variant>

namespace swarm::core::math {

/// lr(t) = lr.
struct ConstantLr {
  double lr{1e-3};
};

/// Inverse-time decay (Riquelme et al. 2018, TF inverse_time_decay without staircase):
/// lr(t) = lr0 / (1 + decay_rate * t / decay_steps).
struct InverseTimeDecayLr {
  double lr0{0.1};
  double decay_rate{0.5};
  double decay_steps{1.0};
};

/// Linear interpolation from lr0 at t = 0 to lr1 at t = horizon, then lr1:
/// lr(t) = lr0 + (lr1 - lr0) * min(t, horizon) / horizon.
struct LinearDecayLr {
  double lr0{1e-3};
  double lr1{1e-5};
  std::int64_t horizon{100000};
};

/// Geometric (log-linear) decay from lr0 at t = 0 to lr1 at t = horizon, then lr1 — the paper's
/// "1e-3 -> 1e-5" (§VII-B, §VII-D): lr(t) = lr0 * (lr1 / lr0)^(min(t, horizon) / horizon).
struct ExponentialDecayLr {
  double lr0{1e-3};
  double lr1{1e-5};
  std::int64_t horizon{100000};
};

using LrSchedule = std::variant<ConstantLr, InverseTimeDecayLr, LinearDecayLr, ExponentialDecayLr>;

/// Throws std::invalid_argument unless every rate is finite and > 0 (lr1 may be 0 for the linear
/// schedule), decay_rate >= 0, decay_steps > 0 and horizon >= 1.
void Validate(const LrSchedule& schedule);

/// Learning rate at step t (t >= 0; throws std::invalid_argument for t < 0). Does not validate
/// the schedule (call Validate once at the boundary).
double LearningRate(const LrSchedule& schedule, std::int64_t t);

}  // namespace swarm::core::math
