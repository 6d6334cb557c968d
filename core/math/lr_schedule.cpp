#include "core/math/lr_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::core::math {
namespace {

bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

// Fraction of the horizon elapsed at step t, in [0, 1].
double Progress(std::int64_t t, std::int64_t horizon) {
  return static_cast<double>(std::min(t, horizon)) / static_cast<double>(horizon);
}

}  // namespace

void Validate(const LrSchedule& schedule) {
  struct Checker {
    void operator()(const ConstantLr& s) const {
      if (!PositiveFinite(s.lr))
        throw std::invalid_argument("ConstantLr: lr must be finite and > 0");
    }
    void operator()(const InverseTimeDecayLr& s) const {
      if (!PositiveFinite(s.lr0)) {
        throw std::invalid_argument("InverseTimeDecayLr: lr0 must be finite and > 0");
      }
      if (!(std::isfinite(s.decay_rate) && s.decay_rate >= 0.0)) {
        throw std::invalid_argument("InverseTimeDecayLr: decay_rate must be finite and >= 0");
      }
      if (!PositiveFinite(s.decay_steps)) {
        throw std::invalid_argument("InverseTimeDecayLr: decay_steps must be finite and > 0");
      }
    }
    void operator()(const LinearDecayLr& s) const {
      if (!PositiveFinite(s.lr0) || !(std::isfinite(s.lr1) && s.lr1 >= 0.0)) {
        throw std::invalid_argument("LinearDecayLr: needs lr0 > 0 and lr1 >= 0, both finite");
      }
      if (s.horizon < 1) throw std::invalid_argument("LinearDecayLr: horizon must be >= 1");
    }
    void operator()(const ExponentialDecayLr& s) const {
      if (!PositiveFinite(s.lr0) || !PositiveFinite(s.lr1)) {
        throw std::invalid_argument("ExponentialDecayLr: lr0 and lr1 must be finite and > 0");
      }
      if (s.horizon < 1) throw std::invalid_argument("ExponentialDecayLr: horizon must be >= 1");
    }
  };
  std::visit(Checker{}, schedule);
}

double LearningRate(const LrSchedule& schedule, std::int64_t t) {
  if (t < 0) throw std::invalid_argument("LearningRate: step t must be >= 0");
  struct Evaluator {
    std::int64_t t;
    double operator()(const ConstantLr& s) const { return s.lr; }
    double operator()(const InverseTimeDecayLr& s) const {
      return s.lr0 / (1.0 + s.decay_rate * static_cast<double>(t) / s.decay_steps);
    }
    double operator()(const LinearDecayLr& s) const {
      return s.lr0 + (s.lr1 - s.lr0) * Progress(t, s.horizon);
    }
    double operator()(const ExponentialDecayLr& s) const {
      return s.lr0 * std::pow(s.lr1 / s.lr0, Progress(t, s.horizon));
    }
  };
  return std::visit(Evaluator{t}, schedule);
}

}  // namespace swarm::core::math
