#pragma once
/// Aggregation over seeds and the output files of `bnl-bench bandit` (DESIGN.md §5 contract).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "bench/bnl_bench/bandit_run.hpp"

namespace swarm::bench {

/// Mean and sample standard deviation (n - 1 denominator; 0 for a single value).
struct MeanStd {
  double mean{0.0};
  double std{0.0};
};
MeanStd Summarise(const std::vector<double>& values);

/// summary.json: the contract fields (algo, env, steps, seeds, final_mean, final_std,
/// wall_seconds_mean) plus realised regret, per-seed finals and the collapse diagnostics.
/// `settings` is copied in as "config".
nlohmann::json MakeSummary(const std::vector<BanditRun>& runs, const char* algo, int steps,
                           const nlohmann::json& settings);

/// regret.csv: step (1-based), mean, std (cumulative pseudo-regret over seeds),
/// realised_mean, realised_std.
void WriteRegretCsv(const std::vector<BanditRun>& runs, const std::filesystem::path& path);

/// regret_per_seed.csv: step (1-based), then per run in seed order seed_<s> (cumulative
/// pseudo-regret of seed s) and realised_seed_<s> (cumulative realised regret).
void WriteRegretPerSeedCsv(const std::vector<BanditRun>& runs, const std::filesystem::path& path);

/// Writes `json` (pretty-printed) to path. Throws std::runtime_error if the file cannot be written.
void WriteJson(const nlohmann::json& json, const std::filesystem::path& path);

}  // namespace swarm::bench
