#pragma once
/// `bnl-bench bandit`: the Mushroom contextual-bandit experiment (paper §VII-A, issue 2).

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "core/learning/bandit_agent.hpp"

namespace swarm::bench {

/// Bad user input (options or dataset file): main prints it and exits with status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Command-line options of `bnl-bench bandit` (defaults: paper §VII-A, DESIGN.md §7).
struct BanditOptions {
  std::string algo{"bnl-ids"};
  int steps{4000};
  int seeds{20};
  /// Seeds run are seed_offset, ..., seed_offset + seeds - 1 (tune on 1000+, report 0-19).
  long long seed_offset{0};
  std::string dataset{"data/mushroom/agaricus-lepiota.data"};
  std::string out;
  int nn_update_interval{50};
  int blr_update_interval{1};
  double lambda{0.1};
  int threads{2};
  /// Shared training hyperparameters (one set for all methods; see docs/results/bandit.md).
  double lr{-1.0};  // < 0: the library default
  std::string optimizer{"adam"};
  double weight_decay{-1.0};  // < 0: the library default
  int initial_pulls{-1};      // round-robin pulls per action first; < 0: the library default
  double lr_decay{-1.0};      // inverse-time decay rate per step; < 0: the library default
  /// "auto" (progress on stderr if it is a terminal), "on" or "off".
  std::string progress{"auto"};
};

/// Registers the subcommand and its options on `app`; the options are written into *options.
CLI::App* AddBanditCommand(CLI::App& app, BanditOptions* options);

/// Runs the experiment and returns 0. Throws UsageError or std::invalid_argument (bad options,
/// missing/empty/truncated/garbled dataset) and std::runtime_error (output not writable).
int RunBanditCommand(const BanditOptions& options);

}  // namespace swarm::bench
