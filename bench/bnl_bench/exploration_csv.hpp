#pragma once
/// exploration.csv of a `bnl-bench mdp` run: what the exploration did between evaluations
/// (core/learning/exploration_log.hpp), one row per seed and interval; tools/plot_mdp.py draws
/// plots/exploration.png from it.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/learning/exploration_log.hpp"

namespace swarm::bench {

/// One seed's intervals, as exploration.csv lists them.
struct SeedExploration {
  std::uint64_t seed{0};
  std::vector<core::learning::ExplorationInterval> intervals;
};

/// exploration.csv: `seed,step,distinct_states_per_episode,non_greedy_share,` then
/// `<q>_p10,<q>_p50,<q>_p90` for q in zeta2, rho2, noise_variance, ratio; one row per seed and
/// interval, in the order given. Throws std::runtime_error when the file cannot be written.
void WriteExplorationCsv(const std::vector<SeedExploration>& runs,
                         const std::filesystem::path& path);

}  // namespace swarm::bench
