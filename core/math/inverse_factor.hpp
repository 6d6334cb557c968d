#pragma once
/// Kernels on the inverse Cholesky factor of a posterior precision (bayes_linreg.hpp).
///
/// With Lambda = L L' (L lower), U = L^-T is upper triangular and Sigma = Lambda^-1 = U U'.
/// Everything a posterior computes becomes a triangular matrix-vector product with U, which
/// has no chain of dependent steps (a triangular solve with L has d of them):
///   L^-1 x = U' x    (epistemic variance |U' phi|^2, the rank-one update's p = L^-1 phi),
///   L^-T z = U z     (Thompson draws, the mean mu = U (U' r)).
///
/// Storage ("packed upper"): the columns of U one after the other, each cut after the SIMD block
/// that holds its diagonal, so a kernel streams through memory once, in whole SIMD blocks. With
/// W the SIMD width, column i of block c = i / W holds rows 0..(c+1)W-1 (rows below i zero) at
/// PackedColumnOffset(i); PackedSize(d) values in all (d = 64, W = 8: 2304 doubles, 18 KB, for
/// the 2080 of the triangle). The zeros add nothing (fma(0, x, s) = s for finite x). Vectors
/// passed as `padded` have PaddedRows(d) entries with a zero tail beyond d.

#include <Eigen/Core>

namespace swarm::core::math {

/// d >= 1 rounded up to a whole number of SIMD blocks of doubles.
Eigen::Index PaddedRows(Eigen::Index d);
/// Number of doubles of a packed upper factor of dimension d.
Eigen::Index PackedSize(Eigen::Index d);
/// Where column i (0-based) of a packed upper factor starts.
Eigen::Index PackedColumnOffset(Eigen::Index i);

/// *packed = the upper triangle of u (d x d; its strictly lower part is ignored), packed.
/// Resized to PackedSize(d) if needed.
void PackUpper(const Eigen::Ref<const Eigen::MatrixXd>& u, Eigen::VectorXd* packed);

/// out = U' x (d entries). u: packed, dimension d; x: padded. Dot form: each entry is a dot
/// product of a column of U with x, SIMD-width columns at a time.
void UpperTransposeTimes(const double* u, Eigen::Index d, const double* x, double* out);

/// |U' x|^2 (= x' Sigma x when U U' = Sigma) without storing U' x. Arguments as above.
double UpperTransposeSquaredNorm(const double* u, Eigen::Index d, const double* x);

/// out = U z (d entries each; out may be z itself). Axpy form: out += z_i U_i over the blocks
/// of column i.
void UpperTimes(const double* u, Eigen::Index d, const double* z, double* out);

/// Rank-one update of the inverse factor to match L <- L M, where M is the lower factor of
/// I + p p' (GGMS method C1, bayes_linreg.cpp): U <- U M^-T. With t_j = 1 + p_0^2 + ... + p_j^2
/// (t_-1 = 1), M^-1 = D^-1 - strictly_lower(beta p') where D = diag(delta), delta_j =
/// sqrt(t_j / t_{j-1}) and beta_j = p_j / sqrt(t_j t_{j-1}), so column j of the new U is
///   U_j / delta_j - beta_j S_j,   S_j = sum_{i < j} p_i U_i (old columns),
/// built from the first column to the last. inv_delta_j = 1 / delta_j; p, inv_delta, beta: d
/// entries; u: packed, dimension d. O(d^2), no allocation.
void UpperRankOneUpdate(const double* p, const double* inv_delta, const double* beta,
                        Eigen::Index d, double* u);

}  // namespace swarm::core::math
