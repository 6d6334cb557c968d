#pragma once
/// `bnl-bench mdp`: train and evaluate the discrete-action agents on episodic MDPs (paper §VII-B;
/// DESIGN.md §5): BNL-IDS, BNL-TS (= BDQN), DQN, Bootstrapped DQN and Bootstrapped IDS over
/// several seeds, writing summary.json,
/// curves.csv and the return plots into --out.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace swarm::bench {

/// Command-line options of `bnl-bench mdp`. Hyperparameter options default to the one set used
/// for every method (docs/results/mdp.md); a negative value means "the default".
struct MdpOptions {
  std::string env{"CartPole-v1"};
  std::string algo{"bnl-ids"};
  int steps{50000};
  int seeds{5};
  long long seed_offset{0};
  std::string out;
  int threads{2};
  int eval_interval{5000};
  int eval_episodes{10};
  bool reward_noise{false};
  std::string progress{"auto"};
  // Overrides of the shared hyperparameters (for tuning on unreported seeds).
  double lr{-1.0};
  int target_update_interval{-1};
  int learning_starts{-1};
  int batch_size{-1};
  int train_steps{-1};
  int train_interval{-1};
  int n_step{-1};
  std::vector<int> hidden_sizes;
  double ids_lambda{-1.0};
  double ids_p{-1.0};          ///< IDS regret exponent p
  std::string ids_scale;       ///< "unit" | "noise-scaled" (empty: the default)
  int ts_interval{-1};         ///< BNL-TS: decisions between draws (0: once per episode)
  std::string ts_scale;        ///< BNL-TS draws: "unit" | "noise-scaled"
  double prior_lambda{-1.0};
  double epsilon_anneal_fraction{-1.0};
  double epsilon_end{-1.0};
  int heads{-1};                        ///< Bootstrapped DQN / IDS: K (default 10)
  std::string boot_mask{"bernoulli"};  ///< bernoulli (p = 0.5) | poisson
};

CLI::App* AddMdpCommand(CLI::App& app, MdpOptions* options);

/// Runs the experiment; returns 0. Throws UsageError (bad options) and std::runtime_error.
int RunMdpCommand(const MdpOptions& options);

}  // namespace swarm::bench
