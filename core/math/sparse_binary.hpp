#pragma once
/// Products of a dense matrix with a batch of sparse BINARY inputs (every entry 0 or 1), the
/// kernels of an MLP's first layer on one-hot contexts (Mushroom: 22 ones among 117 entries).
///
/// A batch of B such inputs of dimension n is stored as its active indices, a fixed number of
/// ones per sample (a CSC layout with constant nnz per column): `active` is nnz x B, column j
/// lists the rows where sample j is 1, each in [0, n) and distinct within the column (a row
/// listed twice counts as an entry of 2). The dense equivalent X (n x B) has X(active(k, j), j)
/// = 1.
///
/// Both kernels cost nnz additions of an m-float column per sample instead of a dense n-row GEMM
/// column; every output column is summed in registers from contiguous input columns
/// (column-major). Their results equal the dense products up to the order of the float summation.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace swarm::core::math {

/// Active indices of a sparse binary batch: nnz x B, column j = the rows where sample j is 1.
using ActiveIndices = Eigen::Matrix<std::int32_t, Eigen::Dynamic, Eigen::Dynamic>;

/// Throws std::invalid_argument unless every entry of `active` is in [0, input_dim) and the
/// batch has at least one column. `what` prefixes the message.
void CheckActiveIndices(const Eigen::Ref<const ActiveIndices>& active, int input_dim,
                        const char* what);

/// out = W X: out.col(j) = sum over k of w.col(active(k, j)) (zero if nnz = 0).
/// w: m x n; out: m x B, resized by the caller. Indices are not checked (see
/// CheckActiveIndices). Allocation-free.
template <typename Scalar>
void SparseBinaryProduct(
    const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& w,
    const Eigen::Ref<const ActiveIndices>& active,
    Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> out);

/// Reusable buffers of SparseBinaryOuterProduct: the batch's indices regrouped by input row
/// (starts: n + 1 offsets into samples; samples: nnz B sample indices). Sized on first use.
struct SparseBinaryTranspose {
  std::vector<std::int32_t> starts;
  std::vector<std::int32_t> cursor;
  std::vector<std::int32_t> samples;
};

/// grad_w = delta X': grad_w.col(c) = sum of delta.col(j) over the samples j with input c
/// active (zero if none). delta: m x B; grad_w: m x n (n = the input dimension). This is the
/// weight gradient dL/dW = delta X' of an affine layer fed by the sparse batch. Indices are not
/// checked. Allocation-free once *scratch has met a batch of this size.
template <typename Scalar>
void SparseBinaryOuterProduct(
    const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& delta,
    const Eigen::Ref<const ActiveIndices>& active, SparseBinaryTranspose* scratch,
    Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> grad_w);

}  // namespace swarm::core::math
