#include "core/math/inverse_factor.hpp"

#include <algorithm>

// GCC 12 false positives on this file's use of Eigen's packets: an SIMD type as a template
// argument "ignores" its alignment attribute (Eigen's own headers silence this the same way),
// and its AVX-512 extract intrinsics read their _mm256_undefined_pd() placeholder.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wignored-attributes"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

namespace swarm::core::math {
namespace {

// Eigen's SIMD packets of doubles (AVX-512: 8 lanes, AVX: 4, SSE: 2), so the kernels follow
// the build's instruction set as Eigen's own products do.
namespace ei = Eigen::internal;
using Packet = ei::packet_traits<double>::type;
constexpr Eigen::Index kWidth = ei::packet_traits<double>::size;
// Row blocks an axpy-form kernel keeps in registers at once: independent FMA chains.
constexpr Eigen::Index kGroup = 4;

// Rows stored for the columns of column block c (through the block's diagonal).
constexpr Eigen::Index BlockRows(Eigen::Index c) { return (c + 1) * kWidth; }

// The dots of the (up to kWidth) columns c0.. of U with x, one per lane; lanes of columns >= d
// are 0. The columns of a block are stored back to back, BlockRows apart.
template <bool kPartial>
Packet ColumnBlockDots(const double* u, Eigen::Index c0, Eigen::Index cols, const double* x) {
  const Eigen::Index rows = BlockRows(c0 / kWidth);
  const double* block = u + PackedColumnOffset(c0);
  ei::PacketBlock<Packet, static_cast<int>(kWidth)> acc;
  for (Eigen::Index k = 0; k < kWidth; ++k) acc.packet[k] = ei::pset1<Packet>(0.0);
  for (Eigen::Index r = 0; r < rows; r += kWidth) {
    const Packet xr = ei::ploadu<Packet>(x + r);
    for (Eigen::Index k = 0; k < kWidth; ++k) {
      if (kPartial && k >= cols) break;
      acc.packet[k] = ei::pmadd(ei::ploadu<Packet>(block + k * rows + r), xr, acc.packet[k]);
    }
  }
  // Lane k of the sum of the transposed accumulators is the horizontal sum of accumulator k.
  ei::ptranspose(acc);
  Packet sum = acc.packet[0];
  for (Eigen::Index k = 1; k < kWidth; ++k) sum = ei::padd(sum, acc.packet[k]);
  return sum;
}

// Calls f(c0, packet) for every block of kWidth columns of U' x.
template <typename F>
void ForEachColumnBlock(const double* u, Eigen::Index d, const double* x, F&& f) {
  Eigen::Index c0 = 0;
  for (; c0 + kWidth <= d; c0 += kWidth) f(c0, ColumnBlockDots<false>(u, c0, kWidth, x));
  if (c0 < d) f(c0, ColumnBlockDots<true>(u, c0, d - c0, x));
}

// Calls f(j, offset of column j, j is the second of its pair) for the columns j = first..d-1,
// unrolled by two so that f can keep the even and odd columns' accumulators in registers.
template <typename F>
void ForEachColumnPair(Eigen::Index first, Eigen::Index d, F&& f) {
  Eigen::Index offset = PackedColumnOffset(first);
  Eigen::Index j = first;
  for (; j + 1 < d; j += 2) {
    f(j, offset, false);
    offset += BlockRows(j / kWidth);
    f(j + 1, offset, true);
    offset += BlockRows((j + 1) / kWidth);
  }
  if (j < d) f(j, offset, false);
}

// Stores the first n (<= kWidth) lanes of v at out.
void StoreHead(const Packet& v, Eigen::Index n, double* out) {
  if (n == kWidth) {
    ei::pstoreu(out, v);
    return;
  }
  alignas(64) double lanes[kWidth];
  ei::pstoreu(lanes, v);
  std::copy(lanes, lanes + n, out);
}

}  // namespace

Eigen::Index PaddedRows(Eigen::Index d) { return (d + kWidth - 1) / kWidth * kWidth; }

Eigen::Index PackedColumnOffset(Eigen::Index i) {
  const Eigen::Index c = i / kWidth;
  return kWidth * kWidth * c * (c + 1) / 2 + (i - c * kWidth) * BlockRows(c);
}

Eigen::Index PackedSize(Eigen::Index d) { return PackedColumnOffset(d); }

void PackUpper(const Eigen::Ref<const Eigen::MatrixXd>& u, Eigen::VectorXd* packed) {
  const Eigen::Index d = u.cols();
  if (packed->size() != PackedSize(d)) packed->resize(PackedSize(d));
  packed->setZero();
  for (Eigen::Index i = 0; i < d; ++i) {
    packed->segment(PackedColumnOffset(i), i + 1) = u.col(i).head(i + 1);
  }
}

void UpperTransposeTimes(const double* u, Eigen::Index d, const double* x, double* out) {
  ForEachColumnBlock(u, d, x, [&](Eigen::Index c0, const Packet& v) {
    StoreHead(v, std::min(kWidth, d - c0), out + c0);
  });
}

double UpperTransposeSquaredNorm(const double* u, Eigen::Index d, const double* x) {
  Packet sum = ei::pset1<Packet>(0.0);
  ForEachColumnBlock(u, d, x, [&](Eigen::Index, const Packet& v) { sum = ei::pmadd(v, v, sum); });
  return ei::predux(sum);
}

void UpperTimes(const double* u, Eigen::Index d, const double* z, double* out) {
  // Row blocks rb0.. rb0 + kGroup - 1 accumulate sum_j z_j U[block, j] over the columns j from
  // the group's first row (column j stores the blocks 0..j / kWidth), even and odd columns in
  // two accumulators (half the FMA chain). Each group reads z_j only for j at or after its own
  // rows and writes its rows last, so out may be z.
  for (Eigen::Index rb0 = 0; rb0 * kWidth < d; rb0 += kGroup) {
    Packet even[kGroup];
    Packet odd[kGroup];
    for (Eigen::Index g = 0; g < kGroup; ++g) even[g] = odd[g] = ei::pset1<Packet>(0.0);
    auto step = [&](Eigen::Index j, Eigen::Index offset, Packet(&acc)[kGroup]) {
      const Packet zj = ei::pset1<Packet>(z[j]);
      const double* col = u + offset + rb0 * kWidth;
      const Eigen::Index blocks = std::min(kGroup, j / kWidth - rb0 + 1);
      for (Eigen::Index g = 0; g < kGroup; ++g) {
        if (g >= blocks) break;
        acc[g] = ei::pmadd(ei::ploadu<Packet>(col + g * kWidth), zj, acc[g]);
      }
    };
    ForEachColumnPair(rb0 * kWidth, d, [&](Eigen::Index j, Eigen::Index offset, bool second) {
      if (second) {
        step(j, offset, odd);
      } else {
        step(j, offset, even);
      }
    });
    for (Eigen::Index g = 0; g < kGroup; ++g) {
      const Eigen::Index row = (rb0 + g) * kWidth;
      if (row < d) StoreHead(ei::padd(even[g], odd[g]), std::min(kWidth, d - row), out + row);
    }
  }
}

void UpperRankOneUpdate(const double* p, const double* inv_delta, const double* beta,
                        Eigen::Index d, double* u) {
  // Row blocks in groups, as UpperTimes: each block's running S is two registers (even and odd
  // columns), so the only chain is one FMA per two columns and block. Blocks below a column's
  // diagonal hold zeros there, and stay exactly zero: (+0) inv_delta - beta (+0) = +0 and
  // p (+0) + (+0) = +0.
  for (Eigen::Index rb0 = 0; rb0 * kWidth < d; rb0 += kGroup) {
    Packet even[kGroup];
    Packet odd[kGroup];
    for (Eigen::Index g = 0; g < kGroup; ++g) even[g] = odd[g] = ei::pset1<Packet>(0.0);
    auto step = [&](Eigen::Index j, Eigen::Index offset, Packet(&sum)[kGroup]) {
      const Packet pj = ei::pset1<Packet>(p[j]);
      const Packet scale = ei::pset1<Packet>(inv_delta[j]);
      const Packet minus_shear = ei::pset1<Packet>(-beta[j]);
      double* col = u + offset + rb0 * kWidth;
      const Eigen::Index blocks = std::min(kGroup, j / kWidth - rb0 + 1);
      for (Eigen::Index g = 0; g < kGroup; ++g) {
        if (g >= blocks) break;
        const Packet old = ei::ploadu<Packet>(col + g * kWidth);
        const Packet s = ei::padd(even[g], odd[g]);
        ei::pstoreu(col + g * kWidth, ei::pmadd(minus_shear, s, ei::pmul(old, scale)));
        sum[g] = ei::pmadd(pj, old, sum[g]);
      }
    };
    ForEachColumnPair(rb0 * kWidth, d, [&](Eigen::Index j, Eigen::Index offset, bool second) {
      if (second) {
        step(j, offset, odd);
      } else {
        step(j, offset, even);
      }
    });
  }
}

}  // namespace swarm::core::math
