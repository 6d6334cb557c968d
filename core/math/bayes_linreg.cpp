#include "core/math/bayes_linreg.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/math/inverse_factor.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::math {

std::optional<PosteriorScale> PosteriorScaleFromName(std::string_view name) {
  if (name == "unit") return PosteriorScale::kUnit;
  if (name == "noise-scaled") return PosteriorScale::kNoiseScaled;
  return std::nullopt;
}

std::string_view PosteriorScaleName(PosteriorScale scale) {
  return scale == PosteriorScale::kUnit ? "unit" : "noise-scaled";
}
namespace {

bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

void CheckFeature(const Eigen::Ref<const Eigen::VectorXd>& phi, int dim, const char* where) {
  if (phi.size() != dim) {
    throw std::invalid_argument(std::string(where) + ": phi has size " +
                                std::to_string(phi.size()) + ", expected " + std::to_string(dim));
  }
}

}  // namespace

BayesLinReg::BayesLinReg(const BayesLinRegConfig& config) : config_(config) {
  if (config.dim < 1) throw std::invalid_argument("BayesLinReg: dim must be >= 1");
  if (!PositiveFinite(config.lambda_prior)) {
    throw std::invalid_argument("BayesLinReg: lambda_prior must be finite and > 0");
  }
  if (!PositiveFinite(config.a0) || !PositiveFinite(config.b0)) {
    throw std::invalid_argument("BayesLinReg: a0 and b0 must be finite and > 0");
  }
  Reset();
}

void BayesLinReg::Reset() {
  const int d = config_.dim;
  const Eigen::Index ld = PaddedRows(d);
  chol_ = Eigen::MatrixXd::Identity(d, d) * std::sqrt(config_.lambda_prior);
  PackUpper(Eigen::MatrixXd::Identity(d, d) / std::sqrt(config_.lambda_prior), &upper_inv_);
  phi_y_ = Eigen::VectorXd::Zero(d);
  mu_ = Eigen::VectorXd::Zero(d);
  padded_ = Eigen::VectorXd::Zero(ld);
  scratch_ = Eigen::VectorXd::Zero(d);
  column_sum_ = Eigen::VectorXd::Zero(d);
  sums_ = Eigen::VectorXd::Zero(d);
  sums_before_ = Eigen::VectorXd::Zero(d);
  diag_scale_ = Eigen::VectorXd::Zero(d);
  inv_diag_scale_ = Eigen::VectorXd::Zero(d);
  shear_ = Eigen::VectorXd::Zero(d);
  yy_ = 0.0;
  count_ = 0;
  RefreshDerived();
}

void BayesLinReg::Update(const Eigen::Ref<const Eigen::VectorXd>& phi, double y) {
  CheckFeature(phi, config_.dim, "BayesLinReg::Update");
  if (!std::isfinite(y) || !phi.allFinite()) {
    throw std::invalid_argument("BayesLinReg::Update: non-finite phi or y");
  }
  // Rank-one Cholesky update L L' + phi phi' = L (I + p p') L' with p = L^-1 phi = U' phi (Gill,
  // Golub, Murray & Saunders 1974, method C1; stable for an added term). The factor of I + p p'
  // is M with M_jj = delta_j = sqrt(t_j / t_{j-1}) and M_ij = p_i beta_j below the diagonal,
  // beta_j = p_j / sqrt(t_j t_{j-1}), t_j = 1 + p_1^2 + ... + p_j^2, so the new factor is
  //   column j of L M = delta_j L_j + beta_j w_j,  w_j = sum_{i > j} p_i L_i  (old columns),
  // built from the last column to the first, and the inverse factor becomes U M^-T
  // (inverse_factor.hpp). p is a product with U, not a solve: nothing in the update is a chain
  // of d dependent steps but the running sums t_j (one add each).
  const int d = config_.dim;
  padded_.head(d) = phi;
  UpperTransposeTimes(upper_inv_.data(), d, padded_.data(), scratch_.data());
  const double* p = scratch_.data();
  double t_prev = 1.0;
  for (int j = 0; j < d; ++j) {
    sums_before_[j] = t_prev;
    t_prev += p[j] * p[j];
    sums_[j] = t_prev;
  }
  diag_scale_ = (sums_.array() / sums_before_.array()).sqrt();
  inv_diag_scale_ = (sums_before_.array() / sums_.array()).sqrt();
  shear_ = scratch_.array() / (sums_.array() * sums_before_.array()).sqrt();
  column_sum_.setZero();
  double* w = column_sum_.data();
  for (int j = d - 1; j >= 0; --j) {
    double* col = chol_.data() + static_cast<Eigen::Index>(j) * d;
    const double delta = diag_scale_[j];
    const double beta = shear_[j];
    const double p_j = p[j];
    for (int i = j; i < d; ++i) {
      const double old = col[i];
      col[i] = delta * old + beta * w[i];
      w[i] += p_j * old;
    }
  }
  UpperRankOneUpdate(p, inv_diag_scale_.data(), shear_.data(), d, upper_inv_.data());
  phi_y_.noalias() += y * phi;
  yy_ += y * y;
  ++count_;
  RefreshDerived();
}

void BayesLinReg::Refit(const Eigen::Ref<const Eigen::MatrixXd>& phi,
                        const Eigen::Ref<const Eigen::VectorXd>& y) {
  const int d = config_.dim;
  if (phi.rows() != d) {
    throw std::invalid_argument("BayesLinReg::Refit: phi has " + std::to_string(phi.rows()) +
                                " rows, expected d = " + std::to_string(d));
  }
  if (phi.cols() != y.size()) {
    throw std::invalid_argument("BayesLinReg::Refit: phi has " + std::to_string(phi.cols()) +
                                " columns but y has " + std::to_string(y.size()) + " entries");
  }
  if (!phi.allFinite() || !y.allFinite()) {
    throw std::invalid_argument("BayesLinReg::Refit: non-finite phi or y");
  }
  // Lambda = lambda I + Phi Phi' (lower triangle via a symmetric rank-k update), then an
  // in-place Cholesky factorisation of that triangle, all in refit_chol_: the posterior changes
  // only once the factor is known to be good (strong guarantee), by a swap that keeps both
  // buffers allocated.
  Eigen::MatrixXd& chol = refit_chol_;
  chol.setZero(d, d);
  chol.diagonal().setConstant(config_.lambda_prior);
  // The rank-n update runs in column chunks whose packed GEMM blocks (d x chunk doubles, <= 64 KB)
  // fit Eigen's stack buffer. One big product heap-allocates blocks of d x n, and glibc returns
  // them to the OS on free, so every Refit paid fresh page faults: measured 0.7 ms instead of
  // 0.05 ms at d = 50, n = 500.
  const Eigen::Index chunk = std::max<Eigen::Index>(8, 8192 / d);
  for (Eigen::Index start = 0; start < phi.cols(); start += chunk) {
    const Eigen::Index len = std::min(chunk, phi.cols() - start);
    chol.selfadjointView<Eigen::Lower>().rankUpdate(phi.middleCols(start, len));
  }
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(chol);
  // Finite phi can still overflow Phi Phi' to infinity, which LLT does not report (inf - inf is
  // NaN, and NaN <= 0 is false): the factor's finiteness is checked as well (the strictly upper
  // triangle is still the zeros of setZero: rankUpdate and LLT touch only the lower one).
  if (llt.info() != Eigen::Success || !chol.allFinite()) {
    throw std::invalid_argument(
        "BayesLinReg::Refit: precision is not positive definite (or overflows)");
  }
  InvertFactor(chol, &refit_upper_inv_);
  if (!refit_upper_inv_.allFinite()) {
    throw std::invalid_argument("BayesLinReg::Refit: the precision's inverse factor overflows");
  }
  chol_.swap(chol);
  upper_inv_.swap(refit_upper_inv_);
  phi_y_.noalias() = phi * y;
  yy_ = y.squaredNorm();
  count_ = static_cast<std::int64_t>(y.size());
  RefreshDerived();
}

void BayesLinReg::InvertFactor(const Eigen::MatrixXd& l, Eigen::VectorXd* u) {
  // U = L^-T: L' U = I by Eigen's blocked triangular solve, O(d^3) (imports and refits only).
  Eigen::MatrixXd square = Eigen::MatrixXd::Identity(l.rows(), l.cols());
  l.triangularView<Eigen::Lower>().transpose().solveInPlace(square);
  PackUpper(square, u);
}

void BayesLinReg::RefreshDerived() {
  // mu = Lambda^-1 r = U (U' r): two triangular products, O(d^2).
  const int d = config_.dim;
  padded_.head(d) = phi_y_;
  UpperTransposeTimes(upper_inv_.data(), d, padded_.data(), mu_.data());
  UpperTimes(upper_inv_.data(), d, mu_.data(), mu_.data());
  a_ = config_.a0 + 0.5 * static_cast<double>(count_);
  // b = b0 + (y'y - mu' Lambda mu)/2 with Lambda mu = r (mu0 = 0). The bracket equals the
  // residual sum of squares plus mu' Lambda0 mu, so it is >= 0; rounding can make it slightly
  // negative when the fit is exact, hence the clamp.
  const double quad = yy_ - mu_.dot(phi_y_);
  b_ = config_.b0 + 0.5 * std::max(quad, 0.0);
}

double BayesLinReg::NoiseVariance() const {
  if (!(a_ > 1.0)) {
    throw std::logic_error("BayesLinReg::NoiseVariance: needs a > 1 (a0 > 1 or more data)");
  }
  return b_ / (a_ - 1.0);
}

double BayesLinReg::PredictMean(const Eigen::Ref<const Eigen::VectorXd>& phi) const {
  CheckFeature(phi, config_.dim, "BayesLinReg::PredictMean");
  return mu_.dot(phi);
}

double BayesLinReg::EpistemicVariance(const Eigen::Ref<const Eigen::VectorXd>& phi,
                                      Eigen::VectorXd* workspace) const {
  double mean = 0.0;
  double zeta2 = 0.0;
  Predict(phi, &mean, &zeta2, workspace);
  return zeta2;
}

void BayesLinReg::Predict(const Eigen::Ref<const Eigen::VectorXd>& phi, double* mean, double* zeta2,
                          Eigen::VectorXd* workspace) const {
  CheckFeature(phi, config_.dim, "BayesLinReg::Predict");
  // phi' Lambda^-1 phi = |U' phi|^2: one triangular product, Sigma never formed.
  Eigen::VectorXd& padded = *workspace;
  PadInto(phi, &padded);
  *mean = mu_.dot(phi);
  *zeta2 = UpperTransposeSquaredNorm(upper_inv_.data(), config_.dim, padded.data());
}

void BayesLinReg::PadInto(const Eigen::Ref<const Eigen::VectorXd>& phi, Eigen::VectorXd* padded) {
  const Eigen::Index ld = PaddedRows(phi.size());
  if (padded->size() != ld) padded->resize(ld);
  padded->head(phi.size()) = phi;
  padded->tail(ld - phi.size()).setZero();
}

void BayesLinReg::Predict(const Eigen::Ref<const Eigen::VectorXd>& phi, PosteriorScale scale,
                          double* mean, double* zeta2, Eigen::VectorXd* workspace) const {
  Predict(phi, mean, zeta2, workspace);
  if (scale == PosteriorScale::kNoiseScaled) *zeta2 *= NoiseVariance();
}

void BayesLinReg::PredictEach(std::span<const BayesLinReg> models,
                              const Eigen::Ref<const Eigen::VectorXd>& phi, PosteriorScale scale,
                              Eigen::VectorXd* mean, Eigen::VectorXd* zeta2,
                              Eigen::MatrixXd* workspace) {
  const auto n = static_cast<Eigen::Index>(models.size());
  if (n == 0) {
    zeta2->resize(0);
    if (mean != nullptr) mean->resize(0);
    return;
  }
  const int d = models.front().Dim();
  for (const BayesLinReg& m : models) CheckFeature(phi, m.Dim(), "BayesLinReg::PredictEach");
  const Eigen::Index ld = PaddedRows(d);
  if (workspace->rows() != ld || workspace->cols() != 1) workspace->resize(ld, 1);
  zeta2->resize(n);
  if (mean != nullptr) mean->resize(n);
  workspace->topRows(d) = phi;
  workspace->bottomRows(ld - d).setZero();
  const double* padded = workspace->data();
  for (Eigen::Index k = 0; k < n; ++k) {
    const BayesLinReg& m = models[static_cast<std::size_t>(k)];
    if (mean != nullptr) (*mean)[k] = m.mu_.dot(phi);
    (*zeta2)[k] = UpperTransposeSquaredNorm(m.upper_inv_.data(), d, padded);
    if (scale == PosteriorScale::kNoiseScaled) (*zeta2)[k] *= m.NoiseVariance();
  }
}

double BayesLinReg::SampleWeights(Rng& rng, PosteriorScale scale, Eigen::VectorXd* w) const {
  const double sigma2 =
      scale == PosteriorScale::kNoiseScaled ? SampleInverseGamma(a_, b_, rng) : 1.0;
  // w = mu + sigma U z has covariance sigma^2 U U' = sigma^2 Lambda^-1 (U = L^-T).
  w->resize(config_.dim);
  FillStandardNormal(rng, *w);
  UpperTimes(upper_inv_.data(), config_.dim, w->data(), w->data());
  *w = mu_ + std::sqrt(sigma2) * (*w);
  return sigma2;
}

double BayesLinReg::SampleValue(const Eigen::Ref<const Eigen::VectorXd>& phi, Rng& rng,
                                Eigen::VectorXd* workspace) const {
  CheckFeature(phi, config_.dim, "BayesLinReg::SampleValue");
  SampleWeights(rng, workspace);
  return workspace->dot(phi);
}

BayesLinRegState BayesLinReg::State() const {
  BayesLinRegState state;
  state.precision_cholesky = chol_;
  state.phi_y = phi_y_;
  state.yy = yy_;
  state.count = count_;
  return state;
}

void BayesLinReg::SetState(const BayesLinRegState& state) {
  const int d = config_.dim;
  if (state.precision_cholesky.rows() != d || state.precision_cholesky.cols() != d ||
      state.phi_y.size() != d) {
    throw std::invalid_argument("BayesLinReg::SetState: state does not have dimension d = " +
                                std::to_string(d));
  }
  const Eigen::VectorXd diag = state.precision_cholesky.diagonal();
  if (!state.precision_cholesky.allFinite() || !(diag.array() > 0.0).all()) {
    throw std::invalid_argument(
        "BayesLinReg::SetState: Cholesky factor must be finite with a positive diagonal");
  }
  if (!state.phi_y.allFinite() || !std::isfinite(state.yy) || state.yy < 0.0 || state.count < 0) {
    throw std::invalid_argument("BayesLinReg::SetState: phi_y, yy or count is invalid");
  }
  InvertFactor(state.precision_cholesky, &refit_upper_inv_);
  if (!refit_upper_inv_.allFinite()) {
    throw std::invalid_argument("BayesLinReg::SetState: the factor's inverse overflows");
  }
  chol_ = state.precision_cholesky;
  chol_.triangularView<Eigen::StrictlyUpper>().setZero();
  upper_inv_.swap(refit_upper_inv_);
  phi_y_ = state.phi_y;
  yy_ = state.yy;
  count_ = state.count;
  RefreshDerived();
}

}  // namespace swarm::core::math
