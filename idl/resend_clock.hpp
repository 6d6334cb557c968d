#pragma once
/// When one side of the lockstep writes its tick's samples again (world_sim/world_node.hpp,
/// "Resend"): after wire::kResendAfter, or after twice the recent typical tick when ticks take
/// longer than that. A tick of a large swarm (1024 robots: 50-100 ms) is then not mistaken for
/// a lost sample, which would make every robot's answer and the world's snapshot go out again
/// each tick (measured: 124 resends per robot over 71 ticks, before). A lost sample is still
/// repaired within two typical ticks. Resends change no result (ticks are answered once).

#include <algorithm>
#include <chrono>

#include "idl/qos_profiles.hpp"

namespace swarm::wire {

class ResendClock {
 public:
  using Duration = std::chrono::steady_clock::duration;

  /// One tick took `tick` (the world: publish to the last command; an agent: one world_state
  /// to the next). Exponential average with weight 1/8.
  void Observe(Duration tick) {
    typical_ = typical_ == Duration::zero() ? tick : typical_ + (tick - typical_) / 8;
  }
  Duration Interval() const {
    return std::max<Duration>(kResendAfter, 2 * typical_);
  }

 private:
  Duration typical_{Duration::zero()};
};

}  // namespace swarm::wire
