#pragma once
/// Bayesian linear regression with a Normal-Inverse-Gamma prior (paper §IV-A, DESIGN.md §6).
///
/// Model: y = w' phi + eps, eps ~ N(0, sigma^2); prior sigma^2 ~ IG(a0, b0),
/// w | sigma^2 ~ N(mu0, sigma^2 Lambda0^-1) with mu0 = 0 and Lambda0 = lambda * I.
/// After n observations (Phi = [phi_1 ... phi_n], d x n; y, n x 1) the posterior is NIG with
///   Lambda = Lambda0 + Phi Phi'                       (precision, d x d)
///   mu     = Lambda^-1 (Lambda0 mu0 + Phi y)          (DESIGN.md §6 correction of §IV-A)
///   a      = a0 + n / 2
///   b      = b0 + (y'y + mu0' Lambda0 mu0 - mu' Lambda mu) / 2.
///
/// Representation: the precision is kept as its lower Cholesky factor L (Lambda = L L', the
/// exported state) and its inverse transpose U = L^-T (Sigma = Lambda^-1 = U U', upper
/// triangular; inverse_factor.hpp), in double precision, together with the sufficient
/// statistics r = Lambda0 mu0 + Phi y, y'y and n. Sigma is never formed; every variance is one
/// triangular product |U' phi|^2, which unlike a solve with L has no chain of d dependent steps.
/// An observation is absorbed by an O(d^2) rank-one update of both factors (Sherman-Morrison on
/// Sigma drifts out of positive definiteness, DESIGN.md §6; the update is GGMS method C1 on L
/// and its inverse on U, see Update). U is rebuilt from L (O(d^3)) only by Refit and SetState.
/// The posterior mean mu = U U' r is cached after each Update/Refit, so predictions cost
/// O(d^2) (variance) and O(d) (mean). Thompson draws reuse the same factor (one product U z
/// per draw, nothing refactorised).
///
/// Thread safety: const methods may run concurrently; they only write caller-owned workspaces.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "core/math/rng.hpp"

namespace swarm::core::math {

/// Which covariance of w the epistemic variance and the Thompson draws use (DESIGN.md §6).
enum class PosteriorScale {
  /// Sigma = Lambda^-1: zeta^2 = phi' Lambda^-1 phi (paper Eq. 7), draws w ~ N(mu, Lambda^-1).
  /// The MDP choice: there the noise variance comes from the C51 head (Eq. 12), and b/(a-1)
  /// collapses with sparse rewards (DoorKey: 1.2 -> 0.0135 in 20k steps).
  kUnit,
  /// (b/(a-1)) Lambda^-1: zeta^2 = (b/(a-1)) phi' Lambda^-1 phi, draws sigma^2 ~ IG(a, b) then
  /// w ~ N(mu, sigma^2 Lambda^-1). The bandit choice, used with sigma^2 = b/(a-1) in Eq. 11 so
  /// the factor cancels in I and an arm with exactly constant rewards keeps a finite I.
  kNoiseScaled,
};

/// "unit" / "noise-scaled" (configs, CLI, summaries); nullopt for anything else.
std::optional<PosteriorScale> PosteriorScaleFromName(std::string_view name);
std::string_view PosteriorScaleName(PosteriorScale scale);

/// Prior hyperparameters of BayesLinReg. Defaults: Riquelme et al. 2018 (Showdown NeuralLinear,
/// DESIGN.md §7): a0 = b0 = 6, lambda = 0.25.
struct BayesLinRegConfig {
  /// Feature dimension d (>= 1).
  int dim{1};
  /// Prior precision scale lambda: Lambda0 = lambda * I (> 0).
  double lambda_prior{0.25};
  /// Inverse-gamma prior shape a0 (= eta in the paper, > 0).
  double a0{6.0};
  /// Inverse-gamma prior scale b0 (= eta in the paper, > 0).
  double b0{6.0};
};

/// The full posterior state, for export (e.g. the `swarm/policy` topic) and import.
/// mu and b are derived quantities; SetState recomputes them from (L, r, yy, n).
struct BayesLinRegState {
  /// Lower Cholesky factor of the precision Lambda (d x d, strictly upper part ignored).
  Eigen::MatrixXd precision_cholesky;
  /// r = Lambda0 mu0 + Phi y = Phi y (d x 1, since mu0 = 0).
  Eigen::VectorXd phi_y;
  /// Sum of squared targets y'y (>= 0).
  double yy{0.0};
  /// Number of observations absorbed (>= 0).
  std::int64_t count{0};
};

/// Normal-Inverse-Gamma Bayesian linear regression of one action's value on features phi.
class BayesLinReg {
 public:
  /// Prior posterior (n = 0). Throws std::invalid_argument if dim < 1 or lambda_prior, a0 or b0
  /// is not finite and > 0.
  explicit BayesLinReg(const BayesLinRegConfig& config);

  /// Back to the prior (forget all observations).
  void Reset();

  /// Absorbs one observation (phi: d x 1, y: scalar) in O(d^2): Cholesky rank-one update
  /// L L' <- L L' + phi phi', r += phi y, y'y += y^2, n += 1, then mu and b are refreshed.
  /// No heap allocation. Throws std::invalid_argument on a size mismatch or non-finite input.
  void Update(const Eigen::Ref<const Eigen::VectorXd>& phi, double y);

  /// Replaces the posterior by the one computed from scratch from all n observations (prior +
  /// data), e.g. after a network retrain changed every feature. phi: d x n, one observation per
  /// COLUMN (the layout of Mlp feature batches); y: n x 1. n = 0 gives the prior. O(n d^2 + d^3).
  /// Throws std::invalid_argument on a size mismatch, non-finite input or a precision that is
  /// not positive definite in floating point (e.g. Phi Phi' overflows); then the posterior is
  /// unchanged (strong guarantee).
  void Refit(const Eigen::Ref<const Eigen::MatrixXd>& phi,
             const Eigen::Ref<const Eigen::VectorXd>& y);

  /// Feature dimension d.
  int Dim() const { return config_.dim; }
  /// The prior hyperparameters this model was built with.
  const BayesLinRegConfig& Config() const { return config_; }
  /// Number of observations absorbed since the last Reset/Refit (Refit sets it to n).
  std::int64_t Count() const { return count_; }

  /// Posterior mean mu (d x 1), cached.
  const Eigen::VectorXd& Mean() const { return mu_; }
  /// Lower Cholesky factor L of the posterior precision Lambda = L L' (d x d; only the lower
  /// triangle is meaningful).
  const Eigen::MatrixXd& PrecisionCholesky() const { return chol_; }
  /// Posterior inverse-gamma shape a = a0 + n/2.
  double A() const { return a_; }
  /// Posterior inverse-gamma scale b (> 0).
  double B() const { return b_; }

  /// Expected noise variance E[sigma^2] = b / (a - 1). Requires a > 1 (true whenever a0 > 1 or
  /// n >= 3); throws std::logic_error otherwise.
  double NoiseVariance() const;

  /// Predictive mean mu' phi (phi: d x 1). O(d). No allocation.
  double PredictMean(const Eigen::Ref<const Eigen::VectorXd>& phi) const;

  /// Epistemic variance zeta^2 = phi' Lambda^-1 phi (Eq. 7, with Sigma = Lambda^-1), i.e. the
  /// variance of w' phi per unit noise variance. One triangular product |U' phi|^2, O(d^2).
  /// workspace: resized to PaddedRows(d) if needed (allocates only then); its content is
  /// overwritten.
  double EpistemicVariance(const Eigen::Ref<const Eigen::VectorXd>& phi,
                           Eigen::VectorXd* workspace) const;

  /// Mean and epistemic variance in one pass: *mean = mu' phi, *zeta2 = phi' Lambda^-1 phi
  /// (Eq. 7). No allocation once workspace has size d. This is the IDS decision kernel.
  void Predict(const Eigen::Ref<const Eigen::VectorXd>& phi, double* mean, double* zeta2,
               Eigen::VectorXd* workspace) const;

  /// As Predict, with the epistemic variance in `scale`: kUnit gives Predict's phi' Lambda^-1
  /// phi, kNoiseScaled (b / (a - 1)) phi' Lambda^-1 phi, the epistemic variance scaled by the
  /// expected noise variance (requires a > 1, std::logic_error otherwise).
  void Predict(const Eigen::Ref<const Eigen::VectorXd>& phi, PosteriorScale scale, double* mean,
               double* zeta2, Eigen::VectorXd* workspace) const;

  /// Predict(phi, scale, ...) for every posterior of `models` (all of dimension d) at one phi:
  /// (*mean)[a] and (*zeta2)[a] (both resized to models.size(); mean may be null), the numbers
  /// of one Predict per posterior, with phi padded once for all of them (the kernel of an IDS
  /// decision). workspace: resized to PaddedRows(d) x 1 if needed. Throws as Predict.
  static void PredictEach(std::span<const BayesLinReg> models,
                          const Eigen::Ref<const Eigen::VectorXd>& phi, PosteriorScale scale,
                          Eigen::VectorXd* mean, Eigen::VectorXd* zeta2,
                          Eigen::MatrixXd* workspace);

  /// Thompson sample (§IV-A) of w, computed as mu + sigma U z (U = L^-T) with z ~ N(0, I):
  ///  - kNoiseScaled: sigma^2 ~ IG(a, b), so w ~ N(mu, sigma^2 Lambda^-1); marginally w is
  ///    Student-t with mean mu and covariance b/(a-1) Lambda^-1;
  ///  - kUnit: sigma^2 = 1, so w ~ N(mu, Lambda^-1) (the Sigma of Eq. 7), nothing drawn for it.
  /// *w is resized to d if needed. Returns the sigma^2 used.
  double SampleWeights(Rng& rng, PosteriorScale scale, Eigen::VectorXd* w) const;
  /// SampleWeights with kNoiseScaled, the paper's §IV-A draw.
  double SampleWeights(Rng& rng, Eigen::VectorXd* w) const {
    return SampleWeights(rng, PosteriorScale::kNoiseScaled, w);
  }

  /// Thompson sample of the value w' phi at one feature vector, without storing w's full
  /// distribution: draws w as SampleWeights and returns w' phi. workspace: resized to d.
  double SampleValue(const Eigen::Ref<const Eigen::VectorXd>& phi, Rng& rng,
                     Eigen::VectorXd* workspace) const;

  /// Snapshot of the sufficient statistics (L, r, y'y, n).
  BayesLinRegState State() const;

  /// Replaces the posterior by an imported state (e.g. received from the learner) and
  /// recomputes mu and b. Throws std::invalid_argument if sizes do not match d, the factor has
  /// a non-positive or non-finite diagonal, or yy/count are negative.
  void SetState(const BayesLinRegState& state);

 private:
  /// mu = U U' r and b = b0 + (y'y - mu' r)/2 (Lambda mu = r); a = a0 + n/2.
  void RefreshDerived();
  /// *u = L^-T in packed upper storage (inverse_factor.hpp), from the lower triangle of l.
  static void InvertFactor(const Eigen::MatrixXd& l, Eigen::VectorXd* u);
  /// *padded = phi followed by zeros up to PaddedRows(d) (resized only if needed).
  static void PadInto(const Eigen::Ref<const Eigen::VectorXd>& phi, Eigen::VectorXd* padded);

  BayesLinRegConfig config_;
  Eigen::MatrixXd chol_;       // L, lower triangular, d x d
  Eigen::VectorXd upper_inv_;  // U = L^-T, packed upper (inverse_factor.hpp)
  Eigen::VectorXd phi_y_;      // r = Phi y, d x 1
  Eigen::VectorXd mu_;         // cached posterior mean, d x 1
  Eigen::VectorXd padded_;     // phi or r with a zero tail, ld x 1
  Eigen::VectorXd scratch_;    // rank-one update: p = L^-1 phi, d x 1
  Eigen::VectorXd column_sum_;  // rank-one update: w_j = sum_{i > j} p_i L_i, d x 1
  Eigen::VectorXd sums_;        // rank-one update: t_j, d x 1
  Eigen::VectorXd sums_before_;  // rank-one update: t_{j-1}, d x 1
  Eigen::VectorXd diag_scale_;   // rank-one update: delta_j, d x 1
  Eigen::VectorXd inv_diag_scale_;  // rank-one update: 1 / delta_j, d x 1
  Eigen::VectorXd shear_;           // rank-one update: beta_j, d x 1
  Eigen::MatrixXd refit_chol_;  // Refit's factor under construction, d x d (swapped into chol_)
  Eigen::VectorXd refit_upper_inv_;  // Refit's/SetState's U under construction (swapped in)
  double yy_{0.0};
  std::int64_t count_{0};
  double a_{0.0};
  double b_{0.0};
};

}  // namespace swarm::core::math
