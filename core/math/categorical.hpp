#pragma once
/// Categorical value distributions on a fixed support (C51, Bellemare, Dabney, Munos 2017; paper
/// §III-D, Eq. 5-6): the kernels of distributional Q-learning, as pure functions.
///
/// A distribution over returns is a probability vector p (K x 1) on the atoms
///   z_i = v_min + i * dz,  dz = (v_max - v_min) / (K - 1),  i = 0..K-1.
/// Networks output logits; a softmax turns each action's K logits into p.

#include <Eigen/Core>

namespace swarm::core::math {

/// The fixed support of a categorical distribution. Defaults: Bellemare et al. 2017 (K = 51,
/// [-10, 10]); a task sets v_min and v_max to bracket its discounted returns.
struct CategoricalSupport {
  int atoms{51};       ///< K >= 2
  double v_min{-10.0};  ///< smallest atom z_0
  double v_max{10.0};   ///< largest atom z_{K-1}, > v_min

  /// Atom spacing dz = (v_max - v_min) / (K - 1).
  double Delta() const { return (v_max - v_min) / (atoms - 1); }
  /// Atom z_i (0 <= i < K).
  double Atom(int i) const { return v_min + i * Delta(); }
};

/// Throws std::invalid_argument unless atoms >= 2 and v_min < v_max are finite.
void Validate(const CategoricalSupport& support);

/// In-place softmax of one column of logits (K x 1), max-shifted so it never overflows.
/// The result is a probability vector (non-negative, sums to 1 up to rounding).
void SoftmaxInPlace(Eigen::Ref<Eigen::VectorXf> logits);

/// Mean sum_i p_i z_i of a distribution p (K x 1) on `support`.
double CategoricalMean(const CategoricalSupport& support,
                       const Eigen::Ref<const Eigen::VectorXf>& p);

/// The means of `blocks` consecutive distributions in `probs` (blocks * K x 1, block b at rows
/// b*K .. b*K+K-1, e.g. one column of a C51 head's probabilities), written to means[0..blocks).
/// Each is summed in atom order exactly as CategoricalMean sums it, so the results are the same
/// bit for bit; the blocks' sums are interleaved (independent chains), about twice as fast as
/// one CategoricalMean per block (docs/benchmarks.md). Requires probs.size() == blocks * K and
/// means.size() == blocks (std::invalid_argument otherwise).
void CategoricalMeans(const CategoricalSupport& support,
                      const Eigen::Ref<const Eigen::VectorXf>& probs, int blocks,
                      Eigen::Ref<Eigen::VectorXd> means);

/// Variance sum_i p_i (z_i - mean)^2 of a distribution p (K x 1) on `support` (>= 0).
double CategoricalVariance(const CategoricalSupport& support,
                           const Eigen::Ref<const Eigen::VectorXf>& p);

/// The projected distributional Bellman target (Bellemare et al. 2017, Algorithm 1):
/// every atom z_j of the next-state distribution p_next moves to Tz_j = r + discount * z_j,
/// clipped to [v_min, v_max], and its mass p_next_j is split between the two neighbouring atoms
/// in proportion to proximity. discount is gamma for a non-terminal transition and 0 for a
/// terminal one (all mass then lands around r). Writes the K x 1 target into *m (resized).
/// Requires p_next of size K; reward and discount finite, discount >= 0.
void ProjectBellmanTarget(const CategoricalSupport& support, double reward, double discount,
                          const Eigen::Ref<const Eigen::VectorXf>& p_next, Eigen::VectorXf* m);

/// Cross-entropy -sum_i m_i log p_i of a target m against p = softmax(logits), and its gradient
/// with respect to the logits, p - m, written into *grad (K x 1, resized). Both K x 1; m a
/// probability vector. Returns the loss (log p floored at log(1e-30) so it stays finite).
float SoftmaxCrossEntropy(const Eigen::Ref<const Eigen::VectorXf>& logits,
                          const Eigen::Ref<const Eigen::VectorXf>& m, Eigen::VectorXf* grad);

}  // namespace swarm::core::math
