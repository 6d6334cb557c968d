#pragma once
/// The safety shield annealed off during training (learning.shield_anneal, issue 20 item 2;
/// docs/results/formation.md): a network trained with the shield leaves the last second before a
/// contact to it (a vetoed action never runs, so its consequence is never seen), and meets those
/// states only once the shield stops applying. So each training episode e applies the shield
/// (learning.safety_shield) with probability
///   p(e) = 1 for e <= from_episode, (to_episode - e) / (to_episode - from_episode) between,
///          0 for e >= to_episode,
/// decided once per episode for every robot alike: u(e) = UnitUniformFromBits(DeriveSeed(run
/// seed, {kShieldAnnealStream, e})) (core/math/sampling.hpp, rng.hpp), uniform in [0, 1),
/// and the shield applies iff u(e) < p(e). No random stream of the run is touched, so an agent
/// over DDS and its in-process twin agree, and a resumed run decides as the uninterrupted one.
/// Frozen policies (evaluation) ignore the anneal: they use the shield as configured.

#include <cstdint>

#include "core/config/learning_config.hpp"

namespace swarm::core::formation {

inline constexpr std::uint64_t kShieldAnnealStream = 0x5A1E1D;

/// p(e) of the file comment; 1 for every episode with the anneal disabled.
double ShieldProbability(const config::ShieldAnnealConfig& anneal, int episode);

/// u(e) < p(e) (file comment): does training episode `episode` of the run seeded `seed` apply
/// the shield? Always true with the anneal disabled.
bool ShieldAppliesInEpisode(const config::ShieldAnnealConfig& anneal, std::uint64_t seed,
                            int episode);

}  // namespace swarm::core::formation
