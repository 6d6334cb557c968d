#include "core/math/inverse_factor.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "core/math/rng.hpp"

namespace swarm::core::math {
namespace {

// Dimensions around every SIMD width (2, 4, 8 doubles) and the kernels' groups of 4 blocks, so
// full and partial column blocks, padded rows and a second row group are all exercised.
constexpr int kDims[] = {1, 2, 3, 5, 8, 9, 16, 17, 31, 32, 33, 50, 64, 65};

Eigen::MatrixXd Normal(int rows, int cols, Rng& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

// A lower Cholesky factor of a well-conditioned SPD matrix I + A A' / d.
Eigen::MatrixXd RandomFactor(int d, Rng& rng) {
  const Eigen::MatrixXd a = Normal(d, d, rng);
  const Eigen::MatrixXd spd =
      Eigen::MatrixXd::Identity(d, d) + a * a.transpose() / static_cast<double>(d);
  return spd.llt().matrixL();
}

// U = L^-T, dense (d x d, upper triangular), from an explicit inverse.
Eigen::MatrixXd DenseInverse(const Eigen::MatrixXd& l) {
  return l.inverse().transpose().triangularView<Eigen::Upper>();
}

Eigen::VectorXd Packed(const Eigen::MatrixXd& u) {
  Eigen::VectorXd packed;
  PackUpper(u, &packed);
  return packed;
}

// The dense matrix a packed factor holds (columns read back at PackedColumnOffset), and whether
// every stored value below a column's diagonal is exactly zero.
Eigen::MatrixXd Unpacked(const Eigen::VectorXd& packed, Eigen::Index d, bool* zeros_below) {
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(d, d);
  *zeros_below = true;
  for (Eigen::Index i = 0; i < d; ++i) {
    const Eigen::Index begin = PackedColumnOffset(i);
    const Eigen::Index end = PackedColumnOffset(i + 1);
    u.col(i).head(i + 1) = packed.segment(begin, i + 1);
    if ((packed.segment(begin + i + 1, end - begin - i - 1).array() != 0.0).any()) {
      *zeros_below = false;
    }
  }
  return u;
}

Eigen::VectorXd Padded(const Eigen::VectorXd& x) {
  Eigen::VectorXd p = Eigen::VectorXd::Zero(PaddedRows(x.size()));
  p.head(x.size()) = x;
  return p;
}

double RelErr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

// The layout: padded vectors are whole SIMD blocks; every column of a packed factor holds its
// diagonal, ends on a block boundary of rows within the padded rows, and the columns tile the
// packed vector without gaps.
TEST(InverseFactor, PackedLayoutCoversEachColumnThroughItsDiagonal) {
  const Eigen::Index width = PaddedRows(1);
  EXPECT_GE(width, 1);
  EXPECT_EQ(PackedColumnOffset(0), 0);
  for (Eigen::Index d = 1; d <= 70; ++d) {
    EXPECT_GE(PaddedRows(d), d);
    EXPECT_LT(PaddedRows(d), d + width);
    EXPECT_EQ(PaddedRows(d) % width, 0);
    const Eigen::Index i = d - 1;
    const Eigen::Index rows = PackedColumnOffset(i + 1) - PackedColumnOffset(i);
    EXPECT_GT(rows, i) << "column " << i;
    EXPECT_LE(rows, PaddedRows(d)) << "column " << i;
    EXPECT_EQ(rows % width, 0) << "column " << i;
    EXPECT_EQ(PackedSize(d), PackedColumnOffset(d));
  }
  // d = 64 with 8 lanes: 2304 doubles for the 2080 of the triangle.
  if (width == 8) {
    EXPECT_EQ(PackedSize(64), 2304);
  }
}

TEST(InverseFactor, PackingRoundTrips) {
  Rng rng(2);
  for (int d : kDims) {
    const Eigen::MatrixXd dense = Normal(d, d, rng);
    bool zeros_below = false;
    const Eigen::MatrixXd back = Unpacked(Packed(dense), d, &zeros_below);
    EXPECT_EQ(back, Eigen::MatrixXd(dense.triangularView<Eigen::Upper>())) << "d = " << d;
    EXPECT_TRUE(zeros_below) << "d = " << d;
  }
}

// The three products against Eigen's dense ones (x's tail beyond d zero, as required).
TEST(InverseFactor, ProductsEqualDenseProducts) {
  Rng rng(3);
  for (int d : kDims) {
    const Eigen::MatrixXd square = DenseInverse(RandomFactor(d, rng));
    const Eigen::VectorXd u = Packed(square);
    const Eigen::VectorXd x = Normal(d, 1, rng);
    const Eigen::VectorXd x_padded = Padded(x);
    Eigen::VectorXd out(d);
    UpperTransposeTimes(u.data(), d, x_padded.data(), out.data());
    const Eigen::VectorXd ref_t = square.transpose() * x;
    // Different summation orders: a few ulp of the entries' magnitudes.
    EXPECT_LT(RelErr(out, ref_t), 1e-14) << "d = " << d;
    EXPECT_NEAR(UpperTransposeSquaredNorm(u.data(), d, x_padded.data()), ref_t.squaredNorm(),
                1e-13 * ref_t.squaredNorm())
        << "d = " << d;
    Eigen::VectorXd z = x;
    UpperTimes(u.data(), d, x.data(), out.data());
    const Eigen::VectorXd ref = square * x;
    EXPECT_LT(RelErr(out, ref), 1e-14) << "d = " << d;
    // In place gives the same bits as out of place.
    UpperTimes(u.data(), d, z.data(), z.data());
    EXPECT_EQ(z, out) << "d = " << d;
  }
}

// The rank-one update of U against the closed form: the new U must be (L_new)^-T for the
// Cholesky factor L_new of L L' + phi phi', i.e. U_new U_new' = (L L' + phi phi')^-1, upper
// triangular with the stored values below each diagonal still exactly zero. Repeated 30 times on one factor, so errors that
// compound would show.
TEST(InverseFactor, RankOneUpdateTracksTheInverseOfTheUpdatedPrecision) {
  Rng rng(5);
  for (int d : kDims) {
    const Eigen::MatrixXd l = RandomFactor(d, rng);
    Eigen::MatrixXd precision = l * l.transpose();
    Eigen::VectorXd u = Packed(DenseInverse(l));
    Eigen::VectorXd p(d), inv_delta(d), beta(d);
    for (int step = 0; step < 30; ++step) {
      const Eigen::VectorXd phi = Normal(d, 1, rng);
      bool unused = false;
      p = Unpacked(u, d, &unused).transpose() * phi;
      double t_prev = 1.0;
      for (int j = 0; j < d; ++j) {
        const double t = t_prev + p[j] * p[j];
        inv_delta[j] = std::sqrt(t_prev / t);
        beta[j] = p[j] / std::sqrt(t * t_prev);
        t_prev = t;
      }
      UpperRankOneUpdate(p.data(), inv_delta.data(), beta.data(), d, u.data());
      precision += phi * phi.transpose();
    }
    bool zeros_below = false;
    const Eigen::MatrixXd square = Unpacked(u, d, &zeros_below);
    const Eigen::MatrixXd sigma = precision.inverse();
    EXPECT_LT(RelErr(square * square.transpose(), sigma), 1e-12) << "d = " << d;
    // U' is the inverse of the closed-form factor (the factor is unique with a positive
    // diagonal, and the update keeps U's diagonal positive).
    const Eigen::MatrixXd l_ref = precision.llt().matrixL();
    EXPECT_LT(RelErr(square.transpose() * l_ref, Eigen::MatrixXd::Identity(d, d)), 1e-12)
        << "d = " << d;
    EXPECT_TRUE((square.diagonal().array() > 0.0).all());
    EXPECT_TRUE(zeros_below) << "d = " << d;
  }
}

}  // namespace
}  // namespace swarm::core::math
