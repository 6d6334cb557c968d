#pragma once
/// `swarm calibrate-gate`: the epistemic gate's threshold (core/config/learning_config.hpp
/// EpistemicGateConfig) from evaluations of a checkpoint on its training distribution.
///
/// The runs are `swarm eval` folders of the checkpoint without a gate (their decisions.csv holds
/// zeta of every learned decision, the quantity the gate compares). The threshold is the q-quantile
/// of those zetas (type-7 interpolation between order statistics: h = (N - 1) q, the value at
/// floor(h) plus (h - floor(h)) times the step to the next), so with q = 0.99 the gate closes on
/// about 1 % of the training distribution's decisions.

#include <filesystem>
#include <vector>

#include "core/config/learning_config.hpp"
#include "learner/checkpoint.hpp"

namespace swarm::orchestrator {

/// Every zeta of `run_dir`/decisions.csv (rows with an empty zeta are no learned decision and are
/// skipped). Throws std::runtime_error naming the file and line of a malformed row or a zeta that
/// is negative or not a number.
std::vector<double> ReadDecisionZetas(const std::filesystem::path& run_dir);

/// The type-7 q-quantile of `values` (file comment), q in [0, 1]. Throws std::invalid_argument
/// for an empty list or q outside [0, 1].
double Quantile(std::vector<double> values, double q);

/// `checkpoint` with the gate on at the q-quantile of the zetas of `runs` and `fallback`.
/// Throws std::invalid_argument when the runs hold no learned decision.
learner::PolicyCheckpoint CalibrateGate(const learner::PolicyCheckpoint& checkpoint,
                                        const std::vector<std::filesystem::path>& runs, double q,
                                        core::config::EpistemicFallback fallback,
                                        std::size_t* decisions);

/// The safety shield the evaluations `runs` played with: learning.safety_shield of each run
/// folder's config.yaml (`swarm eval` writes the config it ran, the checkpoint's shield
/// adopted). Throws std::invalid_argument naming the run when one played without the shield or
/// with another shield than the first run's, and runfiles::ConfigError for a config that does not
/// load.
core::config::SafetyShieldConfig ShieldOfRuns(const std::vector<std::filesystem::path>& runs);

/// `checkpoint` recording `shield` (enabled) as the shield it deploys with, in the header field of
/// the shield it was trained with, so `swarm eval` adopts it (learner::AdoptTrainedFilters) and
/// `--no-shield` turns it off: for a network trained without the shield whose gate was
/// calibrated with one (`swarm calibrate-gate --shield`). Throws std::invalid_argument when the
/// checkpoint already records another shield.
learner::PolicyCheckpoint WithShield(const learner::PolicyCheckpoint& checkpoint,
                                     const core::config::SafetyShieldConfig& shield);

}  // namespace swarm::orchestrator
