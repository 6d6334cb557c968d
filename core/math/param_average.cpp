#include "core/math/param_average.hpp"

#include <cstddef>
#include <stdexcept>

namespace swarm::core::math {

MlpParams AverageParams(const std::vector<MlpParams>& networks) {
  if (networks.empty()) throw std::invalid_argument("AverageParams: no networks");
  const MlpParams& first = networks.front();
  std::vector<double> sum(first.values.size(), 0.0);
  for (const MlpParams& n : networks) {
    if (n.layer_sizes != first.layer_sizes || n.values.size() != first.values.size()) {
      throw std::invalid_argument("AverageParams: the networks differ in shape");
    }
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += n.values[i];
  }
  MlpParams mean;
  mean.layer_sizes = first.layer_sizes;
  mean.values.resize(sum.size());
  const double k = static_cast<double>(networks.size());
  for (std::size_t i = 0; i < sum.size(); ++i) mean.values[i] = static_cast<float>(sum[i] / k);
  return mean;
}

}  // namespace swarm::core::math
