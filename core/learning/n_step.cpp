#include "core/learning/n_step.hpp"

#include <stdexcept>

namespace swarm::core::learning {

NStepAccumulator::NStepAccumulator(int n, double gamma) : n_(n), gamma_(gamma) {
  if (n < 1) throw std::invalid_argument("NStepAccumulator: n must be >= 1");
  if (!(gamma >= 0.0 && gamma <= 1.0)) {
    throw std::invalid_argument("NStepAccumulator: gamma must be in [0, 1]");
  }
}

Transition NStepAccumulator::Front() const {
  Transition out = window_.front();
  out.reward = 0.0;
  double discount = 1.0;
  int k = 0;
  for (const Transition& t : window_) {
    out.reward += discount * t.reward;
    discount *= gamma_;
    ++k;
    out.next_obs = t.next_obs;
    out.terminal = t.terminal;
    if (t.terminal || k == n_) break;
  }
  out.steps = k;
  return out;
}

void NStepAccumulator::Push(const Transition& t, std::vector<Transition>* out) {
  if (t.steps != 1) throw std::invalid_argument("NStepAccumulator::Push: needs one-step input");
  // Sizes first: Eigen's != on vectors of different sizes is undefined behaviour with NDEBUG.
  if (!window_.empty() &&
      (window_.back().terminal || window_.back().next_obs.size() != t.obs.size() ||
       window_.back().next_obs != t.obs)) {
    Flush(out);
  }
  window_.push_back(t);
  if (static_cast<int>(window_.size()) == n_ || t.terminal) {
    // Every window starting before a terminal step ends at it; otherwise only the oldest one is
    // complete.
    const bool drain = t.terminal;
    do {
      out->push_back(Front());
      window_.pop_front();
    } while (drain && !window_.empty());
  }
}

void NStepAccumulator::Flush(std::vector<Transition>* out) {
  while (!window_.empty()) {
    out->push_back(Front());
    window_.pop_front();
  }
}

}  // namespace swarm::core::learning
