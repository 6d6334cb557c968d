#include "core/learning/bootstrap_mask.hpp"

#include <random>
#include <stdexcept>

namespace swarm::core::learning {

void Validate(const BootstrapConfig& config) {
  if (config.num_models < 1) throw std::invalid_argument("BootstrapConfig: num_models < 1");
  if (!(config.probability > 0.0 && config.probability <= 1.0)) {
    throw std::invalid_argument("BootstrapConfig: probability must be in (0, 1]");
  }
}

int DrawBootstrapWeight(const BootstrapConfig& config, math::Rng& rng) {
  if (config.mask == BootstrapMask::kBernoulli) {
    return std::bernoulli_distribution(config.probability)(rng) ? 1 : 0;
  }
  return std::poisson_distribution<int>(1.0)(rng);
}

void DrawBootstrapMask(const BootstrapConfig& config, math::Rng& rng, Eigen::VectorXf* weights) {
  weights->resize(config.num_models);
  for (int k = 0; k < config.num_models; ++k) {
    (*weights)[k] = static_cast<float>(DrawBootstrapWeight(config, rng));
  }
}

}  // namespace swarm::core::learning
