#include "core/math/loss.hpp"

#include <stdexcept>

namespace swarm::core::math {
namespace {

template <typename Scalar>
using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

template <typename Scalar>
void CheckShapes(const Eigen::Ref<const MatrixX<Scalar>>& y,
                 const Eigen::Ref<const MatrixX<Scalar>>& other, const char* what) {
  if (y.cols() < 1) throw std::invalid_argument(std::string(what) + ": empty batch");
  if (other.rows() != y.rows() || other.cols() != y.cols()) {
    throw std::invalid_argument(std::string(what) + ": shapes of y and target/mask differ");
  }
}

}  // namespace

template <typename Scalar>
Scalar MeanSquaredError(const Eigen::Ref<const MatrixX<Scalar>>& y,
                        const Eigen::Ref<const MatrixX<Scalar>>& target, MatrixX<Scalar>* dl_dy) {
  CheckShapes<Scalar>(y, target, "MeanSquaredError");
  const Scalar inv_batch = Scalar(1) / static_cast<Scalar>(y.cols());
  if (dl_dy->rows() != y.rows() || dl_dy->cols() != y.cols()) dl_dy->resize(y.rows(), y.cols());
  dl_dy->noalias() = y - target;
  const Scalar loss = dl_dy->squaredNorm() * inv_batch;
  *dl_dy *= Scalar(2) * inv_batch;
  return loss;
}

template <typename Scalar>
Scalar MaskedMeanSquaredError(const Eigen::Ref<const MatrixX<Scalar>>& y,
                              const Eigen::Ref<const MatrixX<Scalar>>& target,
                              const Eigen::Ref<const MatrixX<Scalar>>& mask,
                              MatrixX<Scalar>* dl_dy) {
  CheckShapes<Scalar>(y, target, "MaskedMeanSquaredError");
  CheckShapes<Scalar>(y, mask, "MaskedMeanSquaredError");
  const Scalar inv_batch = Scalar(1) / static_cast<Scalar>(y.cols());
  if (dl_dy->rows() != y.rows() || dl_dy->cols() != y.cols()) dl_dy->resize(y.rows(), y.cols());
  // select() rather than a product, so a masked-out target that is NaN or inf cannot leak in.
  dl_dy->array() = (mask.array() != Scalar(0)).select(y - target, Scalar(0)).array();
  const Scalar loss = (mask.array() * dl_dy->array().square()).sum() * inv_batch;
  dl_dy->array() *= mask.array() * (Scalar(2) * inv_batch);
  return loss;
}

template float MeanSquaredError<float>(const Eigen::Ref<const Eigen::MatrixXf>&,
                                       const Eigen::Ref<const Eigen::MatrixXf>&, Eigen::MatrixXf*);
template double MeanSquaredError<double>(const Eigen::Ref<const Eigen::MatrixXd>&,
                                         const Eigen::Ref<const Eigen::MatrixXd>&,
                                         Eigen::MatrixXd*);
template float MaskedMeanSquaredError<float>(const Eigen::Ref<const Eigen::MatrixXf>&,
                                             const Eigen::Ref<const Eigen::MatrixXf>&,
                                             const Eigen::Ref<const Eigen::MatrixXf>&,
                                             Eigen::MatrixXf*);
template double MaskedMeanSquaredError<double>(const Eigen::Ref<const Eigen::MatrixXd>&,
                                               const Eigen::Ref<const Eigen::MatrixXd>&,
                                               const Eigen::Ref<const Eigen::MatrixXd>&,
                                               Eigen::MatrixXd*);

}  // namespace swarm::core::math
