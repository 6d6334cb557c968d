#pragma once
/// exploration.csv and plots/exploration.png of a swarm run with a learned policy (issue 19,
/// "exploration you can see"): decisions.csv summarised per interval of episodes with
/// core::learning::ExplorationLog, the same summary `bnl-bench mdp` writes per evaluation.
///
/// exploration.csv: `episode_from,episode_to,decisions,non_greedy_share,` then
/// `<q>_p10,<q>_p50,<q>_p90` for q in zeta2, rho2, noise_variance, ratio (the chosen action's
/// epistemic variance zeta^2 = zeta of decisions.csv squared, Eq. 12 intrinsic variance,
/// posterior noise estimate b/(a-1) and IDS ratio; nan where the rule has none). One row per
/// interval; the last one may hold fewer episodes.

#include <filesystem>

namespace swarm::orchestrator {

/// Writes RUN_DIR/exploration.csv from RUN_DIR/decisions.csv, one row per `interval_episodes`
/// (>= 1) episodes, then draws plots/exploration.png with tools/plot_exploration.py (a missing
/// python3 or matplotlib is logged to plots/plot.log and skipped). Returns false, writing
/// nothing, when the run has no decisions.csv (no learned policy). Throws std::runtime_error for
/// an unreadable or malformed decisions.csv, and runfiles::WriteError (the file and the
/// reason, idl/files/file_write.hpp) for an unwritable exploration.csv, written atomically.
bool WriteExplorationReport(const std::filesystem::path& exe_dir,
                            const std::filesystem::path& run_dir, int interval_episodes);

}  // namespace swarm::orchestrator
