// C51 kernels: the projected Bellman target on hand-worked cases, the softmax cross-entropy
// gradient against finite differences, and the interleaved means against one mean at a time.
#include "core/math/categorical.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace swarm::core::math {
namespace {

const CategoricalSupport kFive{5, 0.0, 4.0};  // atoms 0, 1, 2, 3, 4

Eigen::VectorXf Vec(std::initializer_list<float> v) {
  Eigen::VectorXf x(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (float f : v) x[i++] = f;
  return x;
}

// CategoricalMeans sums each block as CategoricalMean does: equal bit for bit, for block counts
// around its eight lanes, on the formation head's support (51 atoms on [-6, 2]).
TEST(CategoricalTest, InterleavedMeansEqualOneMeanAtATime) {
  const CategoricalSupport support{51, -6.0, 2.0};
  std::mt19937 gen(7);
  std::uniform_real_distribution<float> logit(-4.0f, 4.0f);
  for (const int blocks : {1, 7, 8, 9, 15, 16, 20}) {
    Eigen::VectorXf probs(static_cast<Eigen::Index>(blocks) * support.atoms);
    for (Eigen::Index i = 0; i < probs.size(); ++i) probs[i] = logit(gen);
    const int k = support.atoms;
    for (int b = 0; b < blocks; ++b) SoftmaxInPlace(probs.segment(b * k, k));
    Eigen::VectorXd means(blocks);
    CategoricalMeans(support, probs, blocks, means);
    for (int b = 0; b < blocks; ++b) {
      EXPECT_EQ(means[b], CategoricalMean(support, probs.segment(b * k, k)))
          << blocks << " blocks, block " << b;
    }
  }
  Eigen::VectorXd two(2);
  EXPECT_THROW(CategoricalMeans(kFive, Eigen::VectorXf::Zero(9), 2, two), std::invalid_argument);
}

TEST(CategoricalTest, SupportAtomsAndMoments) {
  EXPECT_DOUBLE_EQ(kFive.Delta(), 1.0);
  EXPECT_DOUBLE_EQ(kFive.Atom(3), 3.0);
  const Eigen::VectorXf p = Vec({0.0f, 0.5f, 0.0f, 0.5f, 0.0f});
  EXPECT_NEAR(CategoricalMean(kFive, p), 2.0, 1e-7);
  EXPECT_NEAR(CategoricalVariance(kFive, p), 1.0, 1e-7);
  EXPECT_THROW(Validate(CategoricalSupport{1, 0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(Validate(CategoricalSupport{5, 1.0, 1.0}), std::invalid_argument);
}

TEST(CategoricalTest, TerminalTargetSplitsAroundTheReward) {
  // discount 0: all mass goes to r = 1.25, between atoms 1 and 2 (0.75 / 0.25).
  Eigen::VectorXf m;
  ProjectBellmanTarget(kFive, 1.25, 0.0, Vec({0.2f, 0.2f, 0.2f, 0.2f, 0.2f}), &m);
  EXPECT_NEAR(m[1], 0.75f, 1e-6f);
  EXPECT_NEAR(m[2], 0.25f, 1e-6f);
  EXPECT_NEAR(m.sum(), 1.0f, 1e-6f);
}

TEST(CategoricalTest, ShiftedAndShrunkDistributionIsProjectedAndClipped) {
  // r = 1, gamma = 0.5: atom j moves to 1 + 0.5 j = 1, 1.5, 2, 2.5, 3.
  Eigen::VectorXf m;
  ProjectBellmanTarget(kFive, 1.0, 0.5, Vec({0.1f, 0.2f, 0.3f, 0.2f, 0.2f}), &m);
  // 1 -> atom 1; 1.5 -> half to 1, half to 2; 2 -> 2; 2.5 -> half 2, half 3; 3 -> 3.
  EXPECT_NEAR(m[0], 0.0f, 1e-6f);
  EXPECT_NEAR(m[1], 0.1f + 0.1f, 1e-6f);
  EXPECT_NEAR(m[2], 0.1f + 0.3f + 0.1f, 1e-6f);
  EXPECT_NEAR(m[3], 0.1f + 0.2f, 1e-6f);
  EXPECT_NEAR(m[4], 0.0f, 1e-6f);
  // Far outside the support everything lands on the edge atom.
  ProjectBellmanTarget(kFive, 100.0, 0.9, Vec({0.1f, 0.2f, 0.3f, 0.2f, 0.2f}), &m);
  EXPECT_NEAR(m[4], 1.0f, 1e-6f);
  ProjectBellmanTarget(kFive, -100.0, 0.9, Vec({0.1f, 0.2f, 0.3f, 0.2f, 0.2f}), &m);
  EXPECT_NEAR(m[0], 1.0f, 1e-6f);
  // The projection keeps the mean whenever nothing is clipped: E = r + gamma E[Z'].
  const Eigen::VectorXf p = Vec({0.1f, 0.2f, 0.3f, 0.2f, 0.2f});
  ProjectBellmanTarget(kFive, 0.7, 0.5, p, &m);
  EXPECT_NEAR(CategoricalMean(kFive, m), 0.7 + 0.5 * CategoricalMean(kFive, p), 1e-6);
  EXPECT_THROW(ProjectBellmanTarget(kFive, 0.0, -1.0, p, &m), std::invalid_argument);
}

TEST(CategoricalTest, SoftmaxIsAProbabilityVectorAndStable) {
  Eigen::VectorXf x = Vec({1000.0f, 1000.0f, 0.0f});
  SoftmaxInPlace(x);
  EXPECT_NEAR(x[0], 0.5f, 1e-6f);
  EXPECT_NEAR(x[1], 0.5f, 1e-6f);
  EXPECT_NEAR(x[2], 0.0f, 1e-6f);
}

TEST(CategoricalTest, CrossEntropyGradientMatchesFiniteDifferences) {
  const Eigen::VectorXf logits = Vec({0.3f, -1.2f, 2.0f, 0.1f, -0.4f});
  const Eigen::VectorXf m = Vec({0.1f, 0.0f, 0.6f, 0.2f, 0.1f});
  Eigen::VectorXf grad;
  const float loss = SoftmaxCrossEntropy(logits, m, &grad);
  // -sum m log softmax, computed directly.
  Eigen::VectorXf p = logits;
  SoftmaxInPlace(p);
  EXPECT_NEAR(loss, -(m.array() * p.array().log()).sum(), 1e-5f);
  for (int i = 0; i < 5; ++i) {
    const float h = 1e-3f;
    Eigen::VectorXf up = logits, down = logits;
    up[i] += h;
    down[i] -= h;
    Eigen::VectorXf unused;
    const float numeric =
        (SoftmaxCrossEntropy(up, m, &unused) - SoftmaxCrossEntropy(down, m, &unused)) / (2 * h);
    EXPECT_NEAR(grad[i], numeric, 2e-3f) << i;
  }
  EXPECT_NEAR(grad.sum(), 0.0f, 1e-6f);  // p - m, both sum to one
}

}  // namespace
}  // namespace swarm::core::math
