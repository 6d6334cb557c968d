#include "core/learning/exploration_log.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::core::learning {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void KeepFinite(double v, std::vector<double>* out) {
  if (std::isfinite(v)) out->push_back(v);
}

// Nearest-rank percentiles of *v (reordered in place); NaN for an empty v.
Percentiles Summarise(std::vector<double>* v) {
  Percentiles out;
  const std::array<double, 3> q{0.1, 0.5, 0.9};
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (v->empty()) {
      out.p[i] = kNaN;
      continue;
    }
    const auto rank = static_cast<std::size_t>(q[i] * static_cast<double>(v->size() - 1) + 0.5);
    std::nth_element(v->begin(), v->begin() + static_cast<std::ptrdiff_t>(rank), v->end());
    out.p[i] = (*v)[rank];
  }
  v->clear();
  return out;
}

}  // namespace

void ExplorationLog::Decision(const DecisionRecord& d) {
  ++decisions_;
  explored_ += d.explored ? 1 : 0;
  KeepFinite(d.zeta2, &zeta2_);
  KeepFinite(d.rho2, &rho2_);
  KeepFinite(d.noise_variance, &noise_variance_);
  KeepFinite(d.ratio, &ratio_);
}

void ExplorationLog::Visit(std::optional<std::uint64_t> state_key) {
  if (!state_key) return;
  discrete_ = true;
  episode_states_.insert(*state_key);
}

void ExplorationLog::EndEpisode() {
  if (!discrete_) return;
  distinct_sum_ += static_cast<double>(episode_states_.size());
  ++episodes_;
  episode_states_.clear();
}

ExplorationInterval ExplorationLog::Close(std::int64_t step) {
  ExplorationInterval e;
  e.step = step;
  e.distinct_states_per_episode = episodes_ > 0 ? distinct_sum_ / episodes_ : kNaN;
  e.non_greedy_share =
      decisions_ > 0 ? static_cast<double>(explored_) / static_cast<double>(decisions_) : kNaN;
  e.zeta2 = Summarise(&zeta2_);
  e.rho2 = Summarise(&rho2_);
  e.noise_variance = Summarise(&noise_variance_);
  e.ratio = Summarise(&ratio_);
  decisions_ = 0;
  explored_ = 0;
  distinct_sum_ = 0.0;
  episodes_ = 0;
  return e;
}

}  // namespace swarm::core::learning
