// Micro-benchmarks of the core/math kernels: BLR update / prediction / Thompson sample / refit,
// one network train step (forward, masked MSE, backward, Adam; dense and sparse binary inputs)
// and the sparse first-layer kernels against the GEMMs they replace. Fixtures are seeded; the
// timed loops reuse workspaces, so they allocate nothing.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "core/math/adam.hpp"
#include "core/math/bayes_linreg.hpp"
#include "core/math/loss.hpp"
#include "core/math/mlp.hpp"
#include "core/math/rng.hpp"
#include "core/math/sparse_binary.hpp"

namespace swarm::core::math {
namespace {

constexpr int kFeaturePool = 256;

// d x kFeaturePool standard normal features, and a model that has absorbed 500 of them.
struct BlrFixture {
  explicit BlrFixture(int d) : model(BayesLinRegConfig{d, 0.25, 6.0, 6.0}), phi(d, kFeaturePool) {
    Rng rng(DeriveSeed(42, {static_cast<std::uint64_t>(d)}));
    std::normal_distribution<double> normal(0.0, 1.0);
    for (Eigen::Index i = 0; i < phi.size(); ++i) phi.data()[i] = normal(rng);
    for (int k = 0; k < 500; ++k) model.Update(phi.col(k % kFeaturePool), normal(rng));
  }
  BayesLinReg model;
  Eigen::MatrixXd phi;
};

void BM_BlrRankOneUpdate(benchmark::State& state) {
  BlrFixture f(static_cast<int>(state.range(0)));
  int k = 0;
  for (auto _ : state) {
    f.model.Update(f.phi.col(k), 0.5);
    k = (k + 1) % kFeaturePool;
  }
  benchmark::DoNotOptimize(f.model.Mean().data());
}
BENCHMARK(BM_BlrRankOneUpdate)->Arg(50)->Arg(64);

// Mean and epistemic variance at one feature vector: the per-action kernel of an IDS decision.
void BM_BlrPredict(benchmark::State& state) {
  BlrFixture f(static_cast<int>(state.range(0)));
  Eigen::VectorXd ws(f.model.Dim());
  int k = 0;
  for (auto _ : state) {
    double mean = 0.0;
    double zeta2 = 0.0;
    f.model.Predict(f.phi.col(k), PosteriorScale::kNoiseScaled, &mean, &zeta2, &ws);
    benchmark::DoNotOptimize(mean);
    benchmark::DoNotOptimize(zeta2);
    k = (k + 1) % kFeaturePool;
  }
}
BENCHMARK(BM_BlrPredict)->Arg(50)->Arg(64);

// One Thompson draw (sigma^2 ~ IG, w ~ N(mu, sigma^2 Lambda^-1)) and its value w' phi.
void BM_BlrThompsonSample(benchmark::State& state) {
  BlrFixture f(static_cast<int>(state.range(0)));
  Eigen::VectorXd ws(f.model.Dim());
  Rng rng(7);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.model.SampleValue(f.phi.col(k), rng, &ws));
    k = (k + 1) % kFeaturePool;
  }
}
BENCHMARK(BM_BlrThompsonSample)->Arg(50)->Arg(64);

// Full refit from n observations (after a network retrain), d = 50.
void BM_BlrRefit(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  BlrFixture f(50);
  Eigen::MatrixXd phi(50, n);
  for (int j = 0; j < n; ++j) phi.col(j) = f.phi.col(j % kFeaturePool);
  const Eigen::VectorXd y = Eigen::VectorXd::Constant(n, 0.5);
  for (auto _ : state) {
    f.model.Refit(phi, y);
    benchmark::DoNotOptimize(f.model.Mean().data());
  }
}
BENCHMARK(BM_BlrRefit)->Arg(500)->Arg(2000)->Unit(benchmark::kMicrosecond);

// How a train-step benchmark feeds its inputs.
enum class Inputs { kDenseNormal, kOneHotDense, kOneHotSparse };

// One minibatch step on a float network: forward, masked MSE on one output per sample, backward,
// Adam. One-hot inputs are Mushroom-like: the input rows are split into `groups` contiguous
// attributes and every sample has exactly one 1 per attribute (Mushroom: 22 of 117), fed either
// as a dense 0/1 matrix or as active indices (the sparse first layer).
void TrainStep(benchmark::State& state, const std::vector<int>& sizes, Inputs inputs, int groups) {
  constexpr int kBatch = 512;
  Rng rng(11);
  Mlp<float> net(sizes, MlpInitConfig{WeightInit::kHeUniform, 0.01, 0.0, 1.0}, rng);
  Adam<float> adam(AdamConfig{}, net.NumParams());
  const int in = sizes.front();
  const int out = sizes.back();
  Eigen::MatrixXf x = Eigen::MatrixXf::Zero(in, kBatch);
  ActiveIndices active(inputs == Inputs::kDenseNormal ? 0 : groups, kBatch);
  Eigen::MatrixXf target = Eigen::MatrixXf::Zero(out, kBatch);
  Eigen::MatrixXf mask = Eigen::MatrixXf::Zero(out, kBatch);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::uniform_int_distribution<int> pick_out(0, out - 1);
  for (int j = 0; j < kBatch; ++j) {
    if (inputs == Inputs::kDenseNormal) {
      for (int i = 0; i < in; ++i) x(i, j) = normal(rng);
    } else {
      for (int g = 0; g < groups; ++g) {
        const int begin = g * in / groups;
        const int end = (g + 1) * in / groups;
        const int row = std::uniform_int_distribution<int>(begin, end - 1)(rng);
        x(row, j) = 1.0f;
        active(g, j) = row;
      }
    }
    const int a = pick_out(rng);
    mask(a, j) = 1.0f;
    target(a, j) = normal(rng);
  }
  Mlp<float>::Workspace ws;
  Eigen::MatrixXf dl_dy;
  Eigen::VectorXf grad;
  for (auto _ : state) {
    if (inputs == Inputs::kOneHotSparse) {
      net.ForwardSparseBinary(active, &ws);
    } else {
      net.Forward(x, &ws);
    }
    MaskedMeanSquaredError<float>(ws.Output(), target, mask, &dl_dy);
    if (inputs == Inputs::kOneHotSparse) {
      net.BackwardSparseBinary(active, dl_dy, &ws, &grad);
    } else {
      net.Backward(x, dl_dy, &ws, &grad);
    }
    adam.Step(1e-3, grad, net.MutableParams());
  }
  benchmark::DoNotOptimize(net.Params().data());
}

void BM_TrainStepMushroom117x50x2(benchmark::State& state) {
  TrainStep(state, {117, 50, 2}, Inputs::kOneHotDense, 22);
}
BENCHMARK(BM_TrainStepMushroom117x50x2)->Unit(benchmark::kMicrosecond);

void BM_TrainStepMushroom117x50x2Sparse(benchmark::State& state) {
  TrainStep(state, {117, 50, 2}, Inputs::kOneHotSparse, 22);
}
BENCHMARK(BM_TrainStepMushroom117x50x2Sparse)->Unit(benchmark::kMicrosecond);

void BM_TrainStep44x64x64x15(benchmark::State& state) {
  TrainStep(state, {44, 64, 64, 15}, Inputs::kDenseNormal, 0);
}
BENCHMARK(BM_TrainStep44x64x64x15)->Unit(benchmark::kMicrosecond);

// The two sparse first-layer kernels alone on a Mushroom-like batch (50 x 117 weights, 512
// samples with 22 ones each), against the dense GEMMs they replace (range(0) = 1: sparse).
void FirstLayerBatch(ActiveIndices* active, Eigen::MatrixXf* x) {
  Rng rng(13);
  active->resize(22, 512);
  x->setZero(117, 512);
  for (int j = 0; j < 512; ++j) {
    for (int g = 0; g < 22; ++g) {
      const int row = std::uniform_int_distribution<int>(g * 117 / 22, (g + 1) * 117 / 22 - 1)(rng);
      (*active)(g, j) = row;
      (*x)(row, j) = 1.0f;
    }
  }
}

// A matrix of uniform [-1, 1) entries from a seeded engine (no Eigen::Random: it uses rand()).
Eigen::MatrixXf SeededUniform(int rows, int cols, std::uint64_t seed) {
  Rng rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Eigen::MatrixXf m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = u(rng);
  return m;
}

void BM_FirstLayerForward(benchmark::State& state) {
  ActiveIndices active;
  Eigen::MatrixXf x;
  FirstLayerBatch(&active, &x);
  const Eigen::MatrixXf w = SeededUniform(50, 117, 21);
  Eigen::MatrixXf out(50, 512);
  for (auto _ : state) {
    if (state.range(0) == 1) {
      SparseBinaryProduct<float>(w, active, out);
    } else {
      for (int c = 0; c < 512; c += 128)
        out.middleCols(c, 128).noalias() = w * x.middleCols(c, 128);
    }
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_FirstLayerForward)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_FirstLayerWeightGradient(benchmark::State& state) {
  ActiveIndices active;
  Eigen::MatrixXf x;
  FirstLayerBatch(&active, &x);
  const Eigen::MatrixXf delta = SeededUniform(50, 512, 22);
  Eigen::MatrixXf grad(50, 117);
  SparseBinaryTranspose scratch;
  for (auto _ : state) {
    if (state.range(0) == 1) {
      SparseBinaryOuterProduct<float>(delta, active, &scratch, grad);
    } else {
      grad.setZero();
      for (int c = 0; c < 512; c += 128) {
        grad.noalias() += delta.middleCols(c, 128) * x.middleCols(c, 128).transpose();
      }
    }
    benchmark::DoNotOptimize(grad.data());
  }
}
BENCHMARK(BM_FirstLayerWeightGradient)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Features of one context (batch of one), as the bandit computes them every step.
void BM_FeaturesOneContext117x50x2(benchmark::State& state) {
  Rng rng(12);
  const Mlp<float> net({117, 50, 2}, MlpInitConfig{}, rng);
  Eigen::MatrixXf x = Eigen::MatrixXf::Zero(117, 1);
  for (int k = 0; k < 22; ++k) x(5 * k, 0) = 1.0f;
  Mlp<float>::Workspace ws;
  for (auto _ : state) {
    net.Forward(x, &ws);
    benchmark::DoNotOptimize(ws.Features().data());
  }
}
BENCHMARK(BM_FeaturesOneContext117x50x2);

}  // namespace
}  // namespace swarm::core::math
