#pragma once
/// One seeded run of a bandit agent on the Mushroom environment, and its aggregation over seeds.

#include <atomic>
#include <cstdint>
#include <vector>

#include "core/envs/mushroom.hpp"
#include "core/learning/agent_diagnostics.hpp"
#include "core/learning/bandit_agent.hpp"

namespace swarm::bench {

/// Result of one run.
struct BanditRun {
  std::uint64_t seed{0};
  /// Cumulative pseudo-regret after step t+1 (expected oracle reward minus expected reward of the
  /// action taken), size = steps.
  std::vector<double> cumulative_pseudo_regret;
  /// Cumulative realised regret: reward the oracle's action drew minus the reward drawn for the
  /// action taken (both from the same draw, so it is 0 whenever the agent matches the oracle).
  std::vector<double> cumulative_realised_regret;
  double wall_seconds{0.0};
  /// Fraction of "eat" actions in the last quarter of the run (the oracle eats ~52%); near 0 means
  /// the agent stopped eating.
  double eat_rate_last_quarter{0.0};
  core::learning::AgentDiagnostics diagnostics{};
  /// Collapse verdict: stopped eating (eat rate < 0.1) or more than half the feature units dead.
  bool collapsed{false};
};

/// Runs `steps` (>= 1) decisions of `algorithm` with master seed `seed`. Streams derived from the
/// seed: agent initialisation, agent decisions/training, mushroom choice and reward noise. The
/// mushroom sequence and reward draws do not depend on the agent, so runs of different algorithms
/// with the same seed are paired (common random numbers). `progress`, if not null, is incremented
/// once per step (relaxed; for display only).
BanditRun RunBandit(const core::envs::MushroomBandit& env,
                    core::learning::BanditAlgorithm algorithm,
                    const core::learning::BanditAgentConfig& config, int steps, std::uint64_t seed,
                    std::atomic<std::uint64_t>* progress = nullptr);

}  // namespace swarm::bench
