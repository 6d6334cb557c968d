// Micro-benchmarks of the exploration decisions over per-action BLR posteriors: IDS (|A| = 2
// and 15, d = 50 and 64) against Thompson sampling on the same posteriors. A decision here is
// everything after the features phi(x) are known: per-action statistics plus the argmin/argmax.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "core/learning/decision_workspace.hpp"
#include "core/learning/ids.hpp"
#include "core/learning/thompson.hpp"
#include "core/math/bayes_linreg.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {
namespace {

constexpr int kFeaturePool = 256;

// |A| posteriors that have each absorbed 300 standard-normal features, and a pool of contexts.
struct DecisionFixture {
  DecisionFixture(int actions, int d) : phi(d, kFeaturePool) {
    math::Rng rng(
        math::DeriveSeed(7, {static_cast<std::uint64_t>(actions), static_cast<std::uint64_t>(d)}));
    std::normal_distribution<double> normal(0.0, 1.0);
    for (Eigen::Index i = 0; i < phi.size(); ++i) phi.data()[i] = normal(rng);
    arms.assign(static_cast<std::size_t>(actions), math::BayesLinReg({d, 0.25, 6.0, 6.0}));
    for (math::BayesLinReg& arm : arms) {
      for (int k = 0; k < 300; ++k) arm.Update(phi.col(k % kFeaturePool), normal(rng));
    }
  }
  std::vector<math::BayesLinReg> arms;
  Eigen::MatrixXd phi;
};

void BM_IdsDecision(benchmark::State& state) {
  DecisionFixture f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  DecisionWorkspace ws;
  const InformationDirected ids;
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(SelectIds(ids, f.arms, f.phi.col(k), &ws));
    k = (k + 1) % kFeaturePool;
  }
}
BENCHMARK(BM_IdsDecision)->Args({2, 50})->Args({2, 64})->Args({15, 50})->Args({15, 64});

void BM_ThompsonDecision(benchmark::State& state) {
  DecisionFixture f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  DecisionWorkspace ws;
  math::Rng rng(11);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(SelectThompson({}, f.arms, f.phi.col(k), rng, &ws));
    k = (k + 1) % kFeaturePool;
  }
}
BENCHMARK(BM_ThompsonDecision)->Args({2, 50})->Args({2, 64})->Args({15, 50})->Args({15, 64});

}  // namespace
}  // namespace swarm::core::learning
