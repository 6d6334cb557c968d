#include "core/math/bayes_linreg.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

// Solves L v = b in place (forward substitution, column-oriented). For the small d of this
// project (tens) a contiguous axpy per column beats Eigen's blocked triangular solver ~3x.
void SolveLowerInPlace(const Eigen::MatrixXd& l, Eigen::VectorXd& v) {
  const Eigen::Index d = l.rows();
  for (Eigen::Index j = 0; j < d; ++j) {
    v(j) /= l(j, j);
    const Eigen::Index rest = d - j - 1;
    if (rest > 0) v.tail(rest).noalias() -= v(j) * l.col(j).tail(rest);
  }
}

// Solves L' v = b in place (back substitution); row j of L' is column j of L, so every step is
// a contiguous dot product.
void SolveLowerTransposeInPlace(const Eigen::MatrixXd& l, Eigen::VectorXd& v) {
  const Eigen::Index d = l.rows();
  for (Eigen::Index j = d - 1; j >= 0; --j) {
    const Eigen::Index rest = d - j - 1;
    double acc = v(j);
    if (rest > 0) acc -= l.col(j).tail(rest).dot(v.tail(rest));
    v(j) = acc / l(j, j);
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
  chol_ = Eigen::MatrixXd::Identity(d, d) * std::sqrt(config_.lambda_prior);
  phi_y_ = Eigen::VectorXd::Zero(d);
  mu_ = Eigen::VectorXd::Zero(d);
  scratch_ = Eigen::VectorXd::Zero(d);
  yy_ = 0.0;
  count_ = 0;
  RefreshDerived();
}

void BayesLinReg::Update(const Eigen::Ref<const Eigen::VectorXd>& phi, double y) {
  CheckFeature(phi, config_.dim, "BayesLinReg::Update");
  if (!std::isfinite(y) || !phi.allFinite()) {
    throw std::invalid_argument("BayesLinReg::Update: non-finite phi or y");
  }
  // Rank-one Cholesky update L L' + x x' (Golub & Van Loan §6.5.4, Givens form). Working on
  // column k below the diagonal keeps every inner loop contiguous in column-major storage.
  const int d = config_.dim;
  scratch_ = phi;
  for (int k = 0; k < d; ++k) {
    const double l_kk = chol_(k, k);
    const double x_k = scratch_(k);
    // sqrt rather than std::hypot (several times slower): entries of L grow like sqrt(n), far
    // from overflow.
    const double r = std::sqrt(l_kk * l_kk + x_k * x_k);
    const double c = r / l_kk;
    const double s = x_k / l_kk;
    chol_(k, k) = r;
    const int rest = d - k - 1;
    if (rest > 0) {
      auto col = chol_.col(k).tail(rest);
      auto x = scratch_.tail(rest);
      col = (col + s * x) / c;
      x = c * x - s * col;
    }
  }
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
  chol_.swap(chol);
  phi_y_.noalias() = phi * y;
  yy_ = y.squaredNorm();
  count_ = static_cast<std::int64_t>(y.size());
  RefreshDerived();
}

void BayesLinReg::RefreshDerived() {
  // mu = Lambda^-1 r by two triangular solves, O(d^2).
  mu_ = phi_y_;
  SolveLowerInPlace(chol_, mu_);
  SolveLowerTransposeInPlace(chol_, mu_);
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
  // phi' Lambda^-1 phi = |L^-1 phi|^2: one forward substitution, Sigma never formed.
  Eigen::VectorXd& v = *workspace;
  v = phi;
  SolveLowerInPlace(chol_, v);
  *mean = mu_.dot(phi);
  *zeta2 = v.squaredNorm();
}

void BayesLinReg::Predict(const Eigen::Ref<const Eigen::VectorXd>& phi, PosteriorScale scale,
                          double* mean, double* zeta2, Eigen::VectorXd* workspace) const {
  Predict(phi, mean, zeta2, workspace);
  if (scale == PosteriorScale::kNoiseScaled) *zeta2 *= NoiseVariance();
}

double BayesLinReg::SampleWeights(Rng& rng, PosteriorScale scale, Eigen::VectorXd* w) const {
  const double sigma2 =
      scale == PosteriorScale::kNoiseScaled ? SampleInverseGamma(a_, b_, rng) : 1.0;
  // w = mu + sigma L^-T z has covariance sigma^2 L^-T L^-1 = sigma^2 Lambda^-1.
  w->resize(config_.dim);
  FillStandardNormal(rng, *w);
  SolveLowerTransposeInPlace(chol_, *w);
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
  chol_ = state.precision_cholesky;
  chol_.triangularView<Eigen::StrictlyUpper>().setZero();
  phi_y_ = state.phi_y;
  yy_ = state.yy;
  count_ = state.count;
  RefreshDerived();
}

}  // namespace swarm::core::math
