#pragma once
/// Regression losses for Mlp training, with their gradient dL/dy in the column-major batch layout
/// of mlp.hpp (outputs x batch). Instantiated for float and double in loss.cpp.

#include <Eigen/Core>

namespace swarm::core::math {

/// Mean squared error over the batch: L = (1/B) sum_j sum_k (y_kj - t_kj)^2, with B = number of
/// columns. Writes dL/dy = (2/B) (y - t) into *dl_dy (resized to y's shape; no allocation when
/// it already has that shape). Returns L. Throws std::invalid_argument on a shape mismatch or an
/// empty batch.
template <typename Scalar>
Scalar MeanSquaredError(
    const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& y,
    const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& target,
    Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>* dl_dy);

/// Masked mean squared error: L = (1/B) sum_j sum_k m_kj (y_kj - t_kj)^2, dL/dy = (2/B) m (y - t).
/// The bandit/Q-learning loss: mask is 1 on the action taken in sample j and 0 elsewhere, so only
/// that output is regressed. Entries of target where the mask is 0 are ignored (may be anything
/// finite or not). Same shapes and errors as MeanSquaredError.
template <typename Scalar>
Scalar MaskedMeanSquaredError(
    const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& y,
    const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& target,
    const Eigen::Ref<const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>& mask,
    Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>* dl_dy);

}  // namespace swarm::core::math
