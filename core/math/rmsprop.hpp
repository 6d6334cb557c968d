#pragma once
/// RMSProp optimiser (Tieleman & Hinton 2012) on a flat parameter vector.
///
///   s <- decay s + (1 - decay) g^2,   theta <- theta - lr * g / (sqrt(s) + eps)   (element-wise)
///
/// Caution (DESIGN.md §6): with s starting at 0 the first step is about lr * g /
/// (sqrt(1-decay)|g|), i.e. ~3 lr per weight for decay 0.9: at lr 0.01-0.1 that kills ReLU units.
/// TensorFlow 1's RMSPropOptimizer (used by Riquelme et al. 2018) starts s at 1, which makes the
/// first steps ~lr * g instead; `initial_mean_square` selects either behaviour.

#include <Eigen/Core>
#include <cstdint>

namespace swarm::core::math {

/// RMSProp hyperparameters.
struct RmsPropConfig {
  /// Decay of the running mean of g^2, in [0, 1). TF default 0.9 (PyTorch's alpha = 0.99).
  double decay{0.9};
  /// Denominator floor, > 0.
  double eps{1e-8};
  /// Initial value of the running mean square s (>= 0): 0 as in PyTorch, 1 as in TF 1.
  double initial_mean_square{0.0};
};

template <typename Scalar>
class RmsProp {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  /// State for num_params parameters (s = initial_mean_square). Throws std::invalid_argument on
  /// a config outside the documented ranges or num_params < 0.
  RmsProp(const RmsPropConfig& config, Eigen::Index num_params);

  /// One update with learning rate lr (>= 0) and gradient grad applied to params in place.
  /// Throws std::invalid_argument on a size mismatch or lr < 0 / not finite.
  void Step(double lr, const Eigen::Ref<const Vector>& grad, Eigen::Ref<Vector> params);

  /// s back to initial_mean_square, step count to 0.
  void Reset();

  std::int64_t StepCount() const { return t_; }
  const RmsPropConfig& Config() const { return config_; }

 private:
  RmsPropConfig config_;
  Vector s_;
  std::int64_t t_{0};
};

}  // namespace swarm::core::math
