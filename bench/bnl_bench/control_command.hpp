#pragma once
/// `bnl-bench control`: train and evaluate DDPG and BDDPG (paper §V-C, §VII-C) on the
/// continuous-action envs over several seeds, writing summary.json and curves.csv into --out
/// (the contract of `bnl-bench mdp`, DESIGN.md §5).

#include <CLI/CLI.hpp>
#include <string>

namespace swarm::bench {

/// Command-line options of `bnl-bench control`. One hyperparameter set for both algorithms.
struct ControlOptions {
  std::string env{"Pendulum-v1"};
  std::string algo{"ddpg"};
  int steps{20000};
  int seeds{5};
  long long seed_offset{0};
  std::string out;
  int threads{2};
  int eval_interval{2000};
  int eval_episodes{5};
  std::string progress{"auto"};
  int draw_interval{-1};   ///< bddpg: train steps a critic draw is held (default: DdpgConfig's)
  std::string draw_scale;  ///< bddpg: "unit" | "noise-scaled" (empty: DdpgConfig's)
  int refit_samples{-1};   ///< bddpg: newest transitions a refit uses (default: DdpgConfig's)
};

CLI::App* AddControlCommand(CLI::App& app, ControlOptions* options);

/// Runs the experiment; returns 0. Throws UsageError (bad options) and std::runtime_error.
int RunControlCommand(const ControlOptions& options);

}  // namespace swarm::bench
