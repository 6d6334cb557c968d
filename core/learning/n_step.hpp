#pragma once
/// n-step returns (Sutton 1988; Rainbow, Hessel et al. 2018): consecutive one-step transitions of
/// one actor become (x_t, a_t, r_t + gamma r_{t+1} + ... + gamma^(n-1) r_{t+n-1}, x_{t+n}) so a
/// reward reaches the state n steps before it in one Bellman backup instead of n. A window stops
/// early at a terminal transition (nothing to bootstrap from) and at the end of a stream (the
/// last transitions of a truncated episode span fewer steps and bootstrap with gamma^steps).

#include <deque>
#include <vector>

#include "core/learning/transition.hpp"

namespace swarm::core::learning {

class NStepAccumulator {
 public:
  /// n >= 1 (1 passes transitions through unchanged), gamma in [0, 1]. Throws
  /// std::invalid_argument otherwise.
  NStepAccumulator(int n, double gamma);

  /// Adds the next one-step transition of the stream (steps must be 1, std::invalid_argument
  /// otherwise) and appends to *out every n-step transition whose window is now complete. A
  /// transition whose obs is not the previous one's next_obs (other values or another size)
  /// starts a new stream (the earlier windows are flushed first): a gap in the experience never
  /// joins unrelated steps.
  void Push(const Transition& t, std::vector<Transition>* out);

  /// Ends the stream (episode end): appends the remaining, shorter windows.
  void Flush(std::vector<Transition>* out);

  int N() const { return n_; }

 private:
  // The n-step transition starting at window_.front().
  Transition Front() const;

  int n_;
  double gamma_;
  std::deque<Transition> window_;
};

}  // namespace swarm::core::learning
