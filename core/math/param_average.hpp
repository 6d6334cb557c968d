#pragma once
/// The element-wise mean of several networks' parameters, the step of stochastic weight
/// averaging (Izmailov et al., "Averaging Weights Leads to Wider Optima and Better
/// Generalization", UAI 2018): theta_avg = (1/K) sum_k theta_k over K networks of one shape,
/// summed in double and rounded to float once.

#include <vector>

#include "core/math/mlp.hpp"

namespace swarm::core::math {

/// Throws std::invalid_argument if `networks` is empty, or their layer sizes or parameter
/// counts differ.
MlpParams AverageParams(const std::vector<MlpParams>& networks);

}  // namespace swarm::core::math
