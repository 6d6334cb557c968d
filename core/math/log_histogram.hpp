#pragma once
/// A fixed-size histogram on a logarithmic axis, for latencies and other positive quantities
/// whose quantiles are wanted over runs of any length in constant memory.
///
/// Bins: `bins_per_decade` equal-ratio bins per decade from `min` to `max` (e.g. 1 us to 1000 s),
/// plus one underflow bin (x < min, including 0 and negatives) and one overflow bin (x >= max).
/// Quantile() answers with the geometric centre of the bin that holds the nearest-rank value, so
/// its relative error is at most 10^(1 / (2 * bins_per_decade)) - 1 (50 per decade: 2.3 %).

#include <cstdint>
#include <vector>

namespace swarm::core::math {

class LogHistogram {
 public:
  /// Throws std::invalid_argument unless 0 < min < max and bins_per_decade > 0.
  LogHistogram(double min, double max, int bins_per_decade);

  void Add(double x);
  /// The q-quantile (q in [0, 1], nearest rank) within the bin resolution; `min` for the
  /// underflow bin, `max` for the overflow bin, 0 when empty.
  double Quantile(double q) const;
  std::uint64_t Count() const { return count_; }

  /// The bin counts (underflow first, overflow last), to persist and restore a histogram.
  const std::vector<std::uint64_t>& Counts() const { return counts_; }
  /// Throws std::invalid_argument if `counts` has another size than Counts().
  void Restore(const std::vector<std::uint64_t>& counts);

 private:
  double min_;
  double max_;
  int bins_per_decade_;
  std::vector<std::uint64_t> counts_;
  std::uint64_t count_{0};
};

}  // namespace swarm::core::math
