#include "core/math/log_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm::core::math {

LogHistogram::LogHistogram(double min, double max, int bins_per_decade)
    : min_(min), max_(max), bins_per_decade_(bins_per_decade) {
  if (!(min > 0.0) || !(max > min) || bins_per_decade <= 0) {
    throw std::invalid_argument("LogHistogram: need 0 < min < max and bins_per_decade > 0");
  }
  const int inner = static_cast<int>(std::ceil(std::log10(max / min) * bins_per_decade));
  counts_.assign(static_cast<std::size_t>(inner) + 2, 0);
}

void LogHistogram::Add(double x) {
  std::size_t bin = 0;
  if (x >= max_) {
    bin = counts_.size() - 1;
  } else if (x >= min_) {
    const auto inner = static_cast<std::size_t>(std::log10(x / min_) * bins_per_decade_);
    bin = std::min(inner + 1, counts_.size() - 2);
  }
  ++counts_[bin];
  ++count_;
}

double LogHistogram::Quantile(double q) const {
  if (count_ == 0) return 0.0;
  const double clamped = std::min(std::max(q, 0.0), 1.0);
  // Nearest rank: the smallest value with at least ceil(q * n) values at or below it (rank 1 for
  // q = 0).
  const auto rank = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(clamped * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (std::size_t bin = 0; bin < counts_.size(); ++bin) {
    seen += counts_[bin];
    if (seen < rank) continue;
    if (bin == 0) return min_;
    if (bin == counts_.size() - 1) return max_;
    const double lower_exponent = static_cast<double>(bin - 1) / bins_per_decade_;
    return min_ * std::pow(10.0, lower_exponent + 0.5 / bins_per_decade_);
  }
  return max_;
}

void LogHistogram::Restore(const std::vector<std::uint64_t>& counts) {
  if (counts.size() != counts_.size()) {
    throw std::invalid_argument("LogHistogram::Restore: " + std::to_string(counts.size()) +
                                " bins for a histogram of " + std::to_string(counts_.size()));
  }
  counts_ = counts;
  count_ = 0;
  for (std::uint64_t c : counts_) count_ += c;
}

}  // namespace swarm::core::math
