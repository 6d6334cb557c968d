#include "idl/realtime_clock.hpp"

#include <stdexcept>

namespace swarm::wire {

RealtimeClock::RealtimeClock(Duration period) : period_(period) {
  if (period_ <= Duration::zero()) {
    throw std::invalid_argument("RealtimeClock: the tick period must be > 0");
  }
}

RealtimeClock::TimePoint RealtimeClock::StartTick(TimePoint now) {
  if (!started_) {
    started_ = true;
    deadline_ = now + period_;
    return deadline_;
  }
  // The previous deadline is this tick's slot; keep the phase unless that leaves this tick
  // less than half a period.
  const TimePoint in_phase = deadline_ + period_;
  if (in_phase - now <= period_ / 2) {
    ++overruns_;
    deadline_ = now + period_;
  } else {
    deadline_ = in_phase;
  }
  return deadline_;
}

}  // namespace swarm::wire
