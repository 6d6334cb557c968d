#pragma once
/// One seeded training run of DDPG or BDDPG (paper §V-C, §VII-C) on a continuous-action env,
/// with periodic evaluation of the deterministic policy.

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "bench/bnl_bench/eval_curve.hpp"
#include "core/learning/ddpg_agent.hpp"

namespace swarm::bench {

struct ControlRunSettings {
  std::string env{"Pendulum-v1"};
  int steps{20000};          ///< environment steps of training, >= 1
  int eval_interval{2000};   ///< evaluate every this many steps (and at the end), >= 1
  int eval_episodes{5};      ///< deterministic-policy episodes per evaluation, >= 1
};

struct ControlRun {
  std::uint64_t seed{0};
  std::vector<EvalPoint> evals;  ///< in step order; the last one is at `steps`
  /// What exploration found, at the same steps as `evals`: the mean return of the training
  /// (behaviour-policy, with action noise) episodes that ended since the previous point; NaN
  /// when none ended. On the sparse Pendulums it counts the steps spent upright.
  std::vector<EvalPoint> training;
  int training_episodes{0};
  double train_seconds{0.0};
  int nonfinite_steps{0};
  int posterior_refits{0};

  double FinalReturn() const { return evals.empty() ? 0.0 : evals.back().mean_return; }
};

/// Trains a DdpgAgent with `config` on settings.env for settings.steps steps under master seed
/// `seed`. Streams derived from the seed: network init, actions, minibatches and weight samples,
/// environment resets, evaluation resets; evaluation episode k resets from the same stream for
/// every algorithm and evaluation (paired). `progress`, if not null, counts steps. Throws
/// std::invalid_argument for an unknown env.
ControlRun RunControl(const core::learning::DdpgConfig& config,
                      const ControlRunSettings& settings, std::uint64_t seed,
                      std::atomic<std::uint64_t>* progress = nullptr);

}  // namespace swarm::bench
