#include "core/math/sparse_binary.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarm::core::math {
namespace {

template <typename Scalar>
using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

// Rows handled per register block: one 64-byte cache line, i.e. one AVX-512 register (or two
// AVX2 ones). A fixed-size block lets Eigen keep the partial sum in registers while the nnz
// columns are added, instead of a load-add-store round trip through the output per column.
template <typename Scalar>
constexpr Eigen::Index kRowBlock = 64 / static_cast<Eigen::Index>(sizeof(Scalar));

template <typename Scalar>
using RowBlock = Eigen::Matrix<Scalar, kRowBlock<Scalar>, 1>;

// Sums the `count` columns listed in `list` over kBlocks row blocks starting at rows[0..kBlocks)
// and stores them at out. Every block has two accumulators (even and odd k), so 2 kBlocks
// independent addition chains are in flight: one chain alone would be bound by the add latency.
template <typename Scalar, int kBlocks>
void SumColumnBlocks(const Scalar* src, Eigen::Index stride, const std::int32_t* list,
                     Eigen::Index count, const Eigen::Index* rows, Scalar* out) {
  using Block = RowBlock<Scalar>;
  Block even[kBlocks];
  Block odd[kBlocks];
  for (int b = 0; b < kBlocks; ++b) {
    even[b] = Eigen::Map<const Block>(src + list[0] * stride + rows[b]);
    odd[b].setZero();
  }
  Eigen::Index k = 1;
  for (; k + 1 < count; k += 2) {
    const Scalar* c0 = src + list[k] * stride;
    const Scalar* c1 = src + list[k + 1] * stride;
    for (int b = 0; b < kBlocks; ++b) {
      odd[b] += Eigen::Map<const Block>(c0 + rows[b]);
      even[b] += Eigen::Map<const Block>(c1 + rows[b]);
    }
  }
  if (k < count) {
    const Scalar* c0 = src + list[k] * stride;
    for (int b = 0; b < kBlocks; ++b) odd[b] += Eigen::Map<const Block>(c0 + rows[b]);
  }
  for (int b = 0; b < kBlocks; ++b) Eigen::Map<Block>(out + rows[b]) = even[b] + odd[b];
}

// out[0, rows) = sum of the `count` columns of src (column stride `stride`) listed in `list`;
// zero if count = 0. Both kernels reduce to this: a forward column sums W's columns, a gradient
// column sums delta's columns.
template <typename Scalar>
void SumListedColumns(const Scalar* src, Eigen::Index stride, Eigen::Index rows,
                      const std::int32_t* list, Eigen::Index count, Scalar* out) {
  constexpr Eigen::Index kBlock = kRowBlock<Scalar>;
  constexpr Eigen::Index kMaxBlocks = 4;
  if (count == 0) {
    std::fill(out, out + rows, Scalar(0));
    return;
  }
  if (rows < kBlock) {
    for (Eigen::Index r = 0; r < rows; ++r) {
      Scalar sum = src[list[0] * stride + r];
      for (Eigen::Index k = 1; k < count; ++k) sum += src[list[k] * stride + r];
      out[r] = sum;
    }
    return;
  }
  // The last block is shifted back to end at `rows` and overlaps its predecessor: the
  // overlapped rows are recomputed with the same additions in the same order, so they get the
  // same values, and no scalar tail loop is needed.
  const Eigen::Index num_blocks = (rows + kBlock - 1) / kBlock;
  for (Eigen::Index first = 0; first < num_blocks; first += kMaxBlocks) {
    Eigen::Index starts[kMaxBlocks];
    const Eigen::Index blocks = std::min(kMaxBlocks, num_blocks - first);
    for (Eigen::Index b = 0; b < blocks; ++b) {
      starts[b] = std::min((first + b) * kBlock, rows - kBlock);
    }
    switch (blocks) {
      case 1:
        SumColumnBlocks<Scalar, 1>(src, stride, list, count, starts, out);
        break;
      case 2:
        SumColumnBlocks<Scalar, 2>(src, stride, list, count, starts, out);
        break;
      case 3:
        SumColumnBlocks<Scalar, 3>(src, stride, list, count, starts, out);
        break;
      default:
        SumColumnBlocks<Scalar, 4>(src, stride, list, count, starts, out);
        break;
    }
  }
}

}  // namespace

void CheckActiveIndices(const Eigen::Ref<const ActiveIndices>& active, int input_dim,
                        const char* what) {
  if (active.cols() < 1) throw std::invalid_argument(std::string(what) + ": empty batch");
  if (active.size() > 0 && (active.minCoeff() < 0 || active.maxCoeff() >= input_dim)) {
    throw std::invalid_argument(std::string(what) + ": active index outside [0, " +
                                std::to_string(input_dim) + ")");
  }
}

template <typename Scalar>
void SparseBinaryProduct(const Eigen::Ref<const MatrixX<Scalar>>& w,
                         const Eigen::Ref<const ActiveIndices>& active,
                         Eigen::Ref<MatrixX<Scalar>> out) {
  for (Eigen::Index j = 0; j < active.cols(); ++j) {
    SumListedColumns<Scalar>(w.data(), w.outerStride(), w.rows(),
                             active.data() + j * active.outerStride(), active.rows(),
                             out.data() + j * out.outerStride());
  }
}

template <typename Scalar>
void SparseBinaryOuterProduct(const Eigen::Ref<const MatrixX<Scalar>>& delta,
                              const Eigen::Ref<const ActiveIndices>& active,
                              SparseBinaryTranspose* scratch, Eigen::Ref<MatrixX<Scalar>> grad_w) {
  // Regroup the batch by input row (a counting sort: CSC of X' from CSC of X), so that each
  // gradient column is a sum of delta columns held in registers. Scattering delta into the
  // gradient instead costs a load and a store per touched block, and was slower.
  const Eigen::Index inputs = grad_w.cols();
  const Eigen::Index nnz = active.rows();
  std::vector<std::int32_t>& starts = scratch->starts;
  std::vector<std::int32_t>& cursor = scratch->cursor;
  std::vector<std::int32_t>& samples = scratch->samples;
  starts.assign(static_cast<std::size_t>(inputs) + 1, 0);
  for (Eigen::Index j = 0; j < active.cols(); ++j) {
    const std::int32_t* idx = active.data() + j * active.outerStride();
    for (Eigen::Index k = 0; k < nnz; ++k) ++starts[static_cast<std::size_t>(idx[k]) + 1];
  }
  for (std::size_t c = 1; c < starts.size(); ++c) starts[c] += starts[c - 1];
  cursor.assign(starts.begin(), starts.end() - 1);
  samples.resize(static_cast<std::size_t>(nnz * active.cols()));
  for (Eigen::Index j = 0; j < active.cols(); ++j) {
    const std::int32_t* idx = active.data() + j * active.outerStride();
    for (Eigen::Index k = 0; k < nnz; ++k) {
      samples[static_cast<std::size_t>(cursor[static_cast<std::size_t>(idx[k])]++)] =
          static_cast<std::int32_t>(j);
    }
  }
  for (Eigen::Index c = 0; c < inputs; ++c) {
    const std::int32_t begin = starts[static_cast<std::size_t>(c)];
    const std::int32_t end = starts[static_cast<std::size_t>(c) + 1];
    SumListedColumns<Scalar>(delta.data(), delta.outerStride(), delta.rows(),
                             samples.data() + begin, end - begin,
                             grad_w.data() + c * grad_w.outerStride());
  }
}

template void SparseBinaryProduct<float>(const Eigen::Ref<const Eigen::MatrixXf>&,
                                         const Eigen::Ref<const ActiveIndices>&,
                                         Eigen::Ref<Eigen::MatrixXf>);
template void SparseBinaryProduct<double>(const Eigen::Ref<const Eigen::MatrixXd>&,
                                          const Eigen::Ref<const ActiveIndices>&,
                                          Eigen::Ref<Eigen::MatrixXd>);
template void SparseBinaryOuterProduct<float>(const Eigen::Ref<const Eigen::MatrixXf>&,
                                              const Eigen::Ref<const ActiveIndices>&,
                                              SparseBinaryTranspose*, Eigen::Ref<Eigen::MatrixXf>);
template void SparseBinaryOuterProduct<double>(const Eigen::Ref<const Eigen::MatrixXd>&,
                                               const Eigen::Ref<const ActiveIndices>&,
                                               SparseBinaryTranspose*, Eigen::Ref<Eigen::MatrixXd>);

}  // namespace swarm::core::math
