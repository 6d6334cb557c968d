// Micro-benchmarks of the MDP agent at the formation task's sizes (obs 81 = 11 + 7 x 10, two
// hidden layers of 64 (the paper) or 128 (the shipped policy), 20 actions, 51 atoms;
// docs/benchmarks.md): one decision of the actor per exploration rule (a forward pass of the C51
// network plus the rule), one minibatch train step of the learner (batch 64 and the paper's
// 512), and one publication (target sync and the refit of all 20 posteriors on 10000
// transitions, over `threads` refit threads: QLearnerConfig::refit_threads). The benchmark
// argument `hidden` is the width of both hidden layers.

#include <benchmark/benchmark.h>

#include <random>

#include "core/learning/mdp_exploration.hpp"
#include "core/learning/q_actor.hpp"
#include "core/learning/q_learner.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {
namespace {

constexpr int kObs = 81;
constexpr int kActions = 20;

QLearnerConfig FormationConfig(int hidden, int batch, int refit_threads) {
  QLearnerConfig c;
  c.network.hidden_sizes = {hidden, hidden};
  c.network.support = {51, -2.0, 2.0};
  c.batch_size = batch;
  c.replay_capacity = 20000;
  c.refit_samples = 10000;
  c.refit_threads = refit_threads;
  return c;
}

// A learner holding 12000 random transitions, trained a little and published once.
QLearner FilledLearner(int hidden, int batch, int refit_threads = 1) {
  math::Rng init(1);
  QLearner learner(kObs, kActions, FormationConfig(hidden, batch, refit_threads), init);
  math::Rng rng(2);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  Transition t;
  t.obs.resize(kObs);
  t.next_obs.resize(kObs);
  for (int i = 0; i < 12000; ++i) {
    for (int k = 0; k < kObs; ++k) {
      t.obs[k] = normal(rng);
      t.next_obs[k] = normal(rng);
    }
    t.action = i % kActions;
    t.reward = -0.01;
    learner.Add(t);
  }
  learner.Train(20, rng);
  learner.Publish();
  return learner;
}

void BM_MdpDecision(benchmark::State& state, MdpExploration rule) {
  const QLearner learner = FilledLearner(static_cast<int>(state.range(0)), 64);
  QActor actor(rule);
  actor.Install(learner.Latest());
  math::Rng rng(3);
  actor.StartEpisode(rng);
  Eigen::MatrixXf obs(kObs, 64);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (Eigen::Index i = 0; i < obs.size(); ++i) obs.data()[i] = normal(rng);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(actor.Act(obs.col(k), rng));
    k = (k + 1) % 64;
  }
}
// The bandit's IDS settings, the MDP defaults before issue 19 (p = 2, lambda = 0.1, zeta^2
// scaled by b/(a-1)), against today's defaults in the same run.
MdpInformationDirected IdsBeforeIssue19() {
  MdpInformationDirected rule;
  rule.ids = InformationDirected{};
  return rule;
}
BENCHMARK_CAPTURE(BM_MdpDecision, ids, MdpExploration{MdpInformationDirected{}})
    ->ArgName("hidden")->Arg(64)->Arg(128);
BENCHMARK_CAPTURE(BM_MdpDecision, ids_before_issue19, MdpExploration{IdsBeforeIssue19()})
    ->ArgName("hidden")->Arg(64)->Arg(128);
BENCHMARK_CAPTURE(BM_MdpDecision, thompson, MdpExploration{MdpThompson{}})
    ->ArgName("hidden")->Arg(64)->Arg(128);
BENCHMARK_CAPTURE(BM_MdpDecision, thompson_per_episode_before_issue19,
                  MdpExploration{MdpThompson{0, math::PosteriorScale::kNoiseScaled}})
    ->ArgName("hidden")->Arg(64)->Arg(128);
BENCHMARK_CAPTURE(BM_MdpDecision, epsilon_greedy, MdpExploration{MdpEpsilonGreedy{}})
    ->ArgName("hidden")->Arg(64)->Arg(128);
BENCHMARK_CAPTURE(BM_MdpDecision, greedy, MdpExploration{MdpGreedy{}})
    ->ArgName("hidden")->Arg(64)->Arg(128);

void BM_MdpTrainStep(benchmark::State& state) {
  QLearner learner =
      FilledLearner(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  math::Rng rng(4);
  for (auto _ : state) benchmark::DoNotOptimize(learner.Train(1, rng).steps);
}
BENCHMARK(BM_MdpTrainStep)
    ->ArgNames({"hidden", "batch"})
    ->ArgsProduct({{64, 128}, {64, 512}})
    ->Unit(benchmark::kMicrosecond);

void BM_MdpPublish(benchmark::State& state) {
  QLearner learner =
      FilledLearner(static_cast<int>(state.range(0)), 64, static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(learner.Publish().version);
}
BENCHMARK(BM_MdpPublish)
    ->ArgNames({"hidden", "threads"})
    ->ArgsProduct({{64, 128}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarm::core::learning
