#include "core/formation/shield_anneal.hpp"

#include <algorithm>

#include "core/math/rng.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::formation {

double ShieldProbability(const config::ShieldAnnealConfig& anneal, int episode) {
  if (!anneal.enabled) return 1.0;
  if (episode <= anneal.from_episode) return 1.0;
  if (episode >= anneal.to_episode) return 0.0;
  return static_cast<double>(anneal.to_episode - episode) /
         static_cast<double>(anneal.to_episode - anneal.from_episode);
}

bool ShieldAppliesInEpisode(const config::ShieldAnnealConfig& anneal, std::uint64_t seed,
                            int episode) {
  if (!anneal.enabled) return true;
  const double u = math::UnitUniformFromBits(
      math::DeriveSeed(seed, {kShieldAnnealStream, static_cast<std::uint64_t>(episode)}));
  return u < ShieldProbability(anneal, episode);
}

}  // namespace swarm::core::formation
