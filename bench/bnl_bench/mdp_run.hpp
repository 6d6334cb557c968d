#pragma once
/// One seeded training run of an MDP agent (paper §VII-B) with periodic greedy evaluation.

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "bench/bnl_bench/eval_curve.hpp"
#include "bench/bnl_bench/exploration_csv.hpp"
#include "core/learning/bootstrapped_mdp_agent.hpp"
#include "core/learning/mdp_agent.hpp"

namespace swarm::bench {

struct MdpRunSettings {
  std::string env{"CartPole-v1"};
  int steps{50000};          ///< environment steps of training, >= 1
  int eval_interval{5000};   ///< evaluate every this many steps (and at the end), >= 1
  int eval_episodes{10};     ///< greedy episodes per evaluation, >= 1
  bool reward_noise{false};  ///< train on heteroscedastic noisy rewards (§VII-B)
};

struct MdpRun {
  std::uint64_t seed{0};
  std::vector<EvalPoint> evals;  ///< in step order; the last one is at `steps`
  /// What the exploration did between evaluations: one interval per EvalPoint, same steps.
  std::vector<core::learning::ExplorationInterval> exploration;
  int training_episodes{0};
  double train_seconds{0.0};  ///< wall seconds of the training loop, evaluations excluded
  /// CPU seconds of the training thread over the same loop (evaluations excluded): the figure
  /// the PyTorch peer is compared on (bench/peers/), steadier than wall time on a busy machine.
  double train_cpu_seconds{0.0};
  int nonfinite_steps{0};
  /// First evaluation step whose mean return reached the env's reward threshold (-1: never).
  std::int64_t first_solved_step{-1};

  double FinalReturn() const { return evals.empty() ? 0.0 : evals.back().mean_return; }
};

/// Trains the agent `config` describes (MakeMdpAgentConfig) on settings.env for settings.steps steps under master seed
/// `seed`. Streams derived from the seed: network init, actions, minibatches, environment resets,
/// reward noise, evaluation resets; evaluation episodes use the same reset seeds for every
/// algorithm (paired). `progress`, if not null, counts steps. Throws std::invalid_argument for
/// an unknown env.
MdpRun RunMdp(const core::learning::MdpAgentConfig& config, const MdpRunSettings& settings,
              std::uint64_t seed, std::atomic<std::uint64_t>* progress = nullptr);
/// The same run for Bootstrapped DQN / IDS (MakeBootstrappedMdpAgentConfig), evaluated greedily
/// on the ensemble mean of the target network (bootstrapped_mdp_agent.hpp).
MdpRun RunMdp(const core::learning::BootstrappedMdpAgentConfig& config,
              const MdpRunSettings& settings, std::uint64_t seed,
              std::atomic<std::uint64_t>* progress = nullptr);

}  // namespace swarm::bench
