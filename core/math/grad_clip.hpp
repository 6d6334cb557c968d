#pragma once
/// Gradient clipping by global norm (Pascanu et al. 2013): if ||g||_2 > max_norm, scale g by
/// max_norm / ||g||_2 so its norm becomes exactly max_norm; otherwise leave it unchanged.

#include <Eigen/Core>

namespace swarm::core::math {

/// Clips the flat gradient in place and returns its norm BEFORE clipping (log it to watch for
/// exploding gradients). max_norm must be finite and > 0 (throws std::invalid_argument).
/// A non-finite gradient norm is returned as is and grad is left untouched: the caller should
/// count it and skip the step (STYLE.md principle 6).
template <typename Scalar>
double ClipByGlobalNorm(Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> grad, double max_norm);

}  // namespace swarm::core::math
