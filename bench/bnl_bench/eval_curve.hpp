#pragma once
/// The learning curve of one training run as `bnl-bench mdp` and `bnl-bench control` record it,
/// and the curves.csv both write from their seeds' runs (tools/plot_mdp.py draws it).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "bench/bnl_bench/bandit_report.hpp"
#include "core/envs/env_step.hpp"
#include "core/math/rng.hpp"

namespace swarm::bench {

/// Mean undiscounted (noise-free) return of the deterministic policy (greedy, or the actor
/// without action noise) at one point of training.
struct EvalPoint {
  std::int64_t step{0};
  double train_seconds{0.0};  ///< wall time spent training up to this step (evaluations excluded)
  double mean_return{0.0};
};

/// Mean return of `episodes` episodes of the deterministic policy `act` (observation -> action) on
/// `env`, a core/envs DiscreteEnv or ContinuousEnv (Reset and Step found by argument-dependent
/// lookup); episode k resets from the stream (seed, eval_stream, k), so every evaluation and
/// every algorithm meets the same episodes.
template <class Env, class Policy>
double MeanEpisodeReturn(Env& env, Policy&& act, int episodes, std::uint64_t seed,
                         std::uint64_t eval_stream) {
  double total = 0.0;
  for (int k = 0; k < episodes; ++k) {
    core::math::Rng reset_rng =
        core::math::MakeRng(seed, {eval_stream, static_cast<std::uint64_t>(k)});
    Eigen::VectorXf obs = Reset(env, reset_rng);
    for (;;) {
      const core::envs::EnvStep s = Step(env, act(obs));
      total += s.reward;
      if (s.terminated || s.truncated) break;
      obs = s.observation;
    }
  }
  return total / episodes;
}

/// curves.csv: `step,mean,std,train_seconds_mean,seed_<s>...`, one row per evaluation point: the
/// mean and std of the return over seeds, the mean training wall time [s], then each seed's
/// return. `Run` has `seed` and `evals` (std::vector<EvalPoint>, the same steps in every run).
/// Throws std::runtime_error when the file cannot be written.
template <class Run>
void WriteCurvesCsv(const std::vector<Run>& runs, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << "step,mean,std,train_seconds_mean";
  for (const Run& r : runs) out << ",seed_" << r.seed;
  out << "\n";
  for (std::size_t i = 0; i < runs.front().evals.size(); ++i) {
    std::vector<double> returns, seconds;
    for (const Run& r : runs) {
      returns.push_back(r.evals[i].mean_return);
      seconds.push_back(r.evals[i].train_seconds);
    }
    const MeanStd m = Summarise(returns);
    out << runs.front().evals[i].step << "," << m.mean << "," << m.std << ","
        << Summarise(seconds).mean;
    for (double v : returns) out << "," << v;
    out << "\n";
  }
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace swarm::bench
