#include "core/math/sparse_binary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/math/loss.hpp"
#include "core/math/mlp.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::math {
namespace {

// A batch of `batch` inputs of dimension `dim`, each with `nnz` distinct ones at random rows:
// the active indices and the equivalent dense 0/1 matrix.
template <typename Scalar>
void RandomSparseBatch(int dim, int nnz, int batch, Rng& rng, ActiveIndices* active,
                       Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>* dense) {
  active->resize(nnz, batch);
  dense->setZero(dim, batch);
  std::vector<int> rows(static_cast<std::size_t>(dim));
  for (int j = 0; j < batch; ++j) {
    std::iota(rows.begin(), rows.end(), 0);
    std::shuffle(rows.begin(), rows.end(), rng);
    for (int k = 0; k < nnz; ++k) {
      (*active)(k, j) = rows[static_cast<std::size_t>(k)];
      (*dense)(rows[static_cast<std::size_t>(k)], j) = Scalar(1);
    }
  }
}

Eigen::MatrixXd RandomMatrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

struct Case {
  int dim;
  int nnz;
  int rows;  // rows of W / delta: below, at, and above the 16-float / 8-double register block
};
const std::vector<Case> kCases = {{117, 22, 50}, {117, 22, 16}, {30, 5, 7},  {40, 1, 33},
                                  {12, 12, 64},  {9, 0, 20},    {117, 22, 8}};

// Both kernels against the dense products, in double (results equal to ~1e-15).
TEST(SparseBinary, KernelsMatchDenseProducts) {
  Rng rng(3);
  for (const Case& c : kCases) {
    SCOPED_TRACE(::testing::Message() << c.dim << " " << c.nnz << " " << c.rows);
    ActiveIndices active;
    Eigen::MatrixXd x;
    RandomSparseBatch<double>(c.dim, c.nnz, 37, rng, &active, &x);
    const Eigen::MatrixXd w = RandomMatrix(c.rows, c.dim, rng);
    Eigen::MatrixXd out(c.rows, 37);
    SparseBinaryProduct<double>(w, active, out);
    EXPECT_LT((out - w * x).cwiseAbs().maxCoeff(), 1e-12);

    const Eigen::MatrixXd delta = RandomMatrix(c.rows, 37, rng);
    Eigen::MatrixXd grad = RandomMatrix(c.rows, c.dim, rng);  // overwritten, not added to
    SparseBinaryTranspose scratch;
    SparseBinaryOuterProduct<double>(delta, active, &scratch, grad);
    EXPECT_LT((grad - delta * x.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// The Mlp's sparse path against its dense path: every layer's activations and the full
// parameter gradient, in double (to 1e-12) and in float (to float rounding).
template <typename Scalar>
void CheckMlpSparseMatchesDense(double tolerance) {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Rng rng(5);
  for (const Case& c : kCases) {
    for (const std::vector<int>& hidden : {std::vector<int>{c.rows}, std::vector<int>{c.rows, 9}}) {
      SCOPED_TRACE(::testing::Message() << c.dim << " " << c.nnz << " " << hidden.size());
      std::vector<int> sizes{c.dim};
      sizes.insert(sizes.end(), hidden.begin(), hidden.end());
      sizes.push_back(3);
      Mlp<Scalar> net(sizes, MlpInitConfig{WeightInit::kHeUniform, 0.05, 0.1, 1.0}, rng);
      ActiveIndices active;
      Matrix x;
      RandomSparseBatch<Scalar>(c.dim, c.nnz, 64, rng, &active, &x);
      const Matrix target = RandomMatrix(3, 64, rng).cast<Scalar>();

      typename Mlp<Scalar>::Workspace dense_ws;
      typename Mlp<Scalar>::Workspace sparse_ws;
      net.Forward(x, &dense_ws);
      net.ForwardSparseBinary(active, &sparse_ws);
      ASSERT_EQ(dense_ws.activations.size(), sparse_ws.activations.size());
      for (std::size_t l = 0; l < dense_ws.activations.size(); ++l) {
        const Matrix& a = dense_ws.activations[l];
        EXPECT_LT((a - sparse_ws.activations[l]).cwiseAbs().maxCoeff(),
                  tolerance * std::max<double>(1.0, a.cwiseAbs().maxCoeff()))
            << "layer " << l + 1;
      }

      Matrix dl_dy;
      MeanSquaredError<Scalar>(dense_ws.Output(), target, &dl_dy);
      typename Mlp<Scalar>::Vector dense_grad;
      typename Mlp<Scalar>::Vector sparse_grad;
      net.Backward(x, dl_dy, &dense_ws, &dense_grad);
      net.BackwardSparseBinary(active, dl_dy, &sparse_ws, &sparse_grad);
      ASSERT_EQ(dense_grad.size(), sparse_grad.size());
      EXPECT_LT((dense_grad - sparse_grad).cwiseAbs().maxCoeff(),
                tolerance * std::max<double>(1.0, dense_grad.cwiseAbs().maxCoeff()));
      // The comparison is not vacuous: the first layer's weights do get a gradient.
      if (c.nnz > 0) {
        EXPECT_GT(dense_grad.head(net.Weight(1).size()).norm(), 0.0);
      }
    }
  }
}

TEST(SparseBinary, MlpSparsePathMatchesDenseDouble) { CheckMlpSparseMatchesDense<double>(1e-12); }
TEST(SparseBinary, MlpSparsePathMatchesDenseFloat) { CheckMlpSparseMatchesDense<float>(1e-5); }

TEST(SparseBinary, RejectsBadIndicesAndEmptyBatch) {
  Rng rng(9);
  const Mlp<float> net({10, 4, 2}, MlpInitConfig{}, rng);
  Mlp<float>::Workspace ws;
  ActiveIndices active(2, 3);
  active << 0, 1, 2, 3, 4, 10;
  EXPECT_THROW(net.ForwardSparseBinary(active, &ws), std::invalid_argument);
  active(1, 2) = -1;
  EXPECT_THROW(net.ForwardSparseBinary(active, &ws), std::invalid_argument);
  EXPECT_THROW(net.ForwardSparseBinary(ActiveIndices(2, 0), &ws), std::invalid_argument);
  active(1, 2) = 9;
  net.ForwardSparseBinary(active, &ws);
  Eigen::VectorXf grad;
  EXPECT_THROW(net.BackwardSparseBinary(active, Eigen::MatrixXf::Zero(2, 4), &ws, &grad),
               std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::math
