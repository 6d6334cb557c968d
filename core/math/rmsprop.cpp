#include "core/math/rmsprop.hpp"

#include <cmath>
#include <stdexcept>

namespace swarm::core::math {

template <typename Scalar>
RmsProp<Scalar>::RmsProp(const RmsPropConfig& config, Eigen::Index num_params) : config_(config) {
  if (!(config.decay >= 0.0 && config.decay < 1.0)) {
    throw std::invalid_argument("RmsProp: decay must be in [0, 1)");
  }
  if (!(std::isfinite(config.eps) && config.eps > 0.0)) {
    throw std::invalid_argument("RmsProp: eps must be finite and > 0");
  }
  if (!(std::isfinite(config.initial_mean_square) && config.initial_mean_square >= 0.0)) {
    throw std::invalid_argument("RmsProp: initial_mean_square must be finite and >= 0");
  }
  if (num_params < 0) throw std::invalid_argument("RmsProp: num_params must be >= 0");
  s_ = Vector::Constant(num_params, Scalar(config.initial_mean_square));
}

template <typename Scalar>
void RmsProp<Scalar>::Step(double lr, const Eigen::Ref<const Vector>& grad,
                           Eigen::Ref<Vector> params) {
  if (grad.size() != s_.size() || params.size() != s_.size()) {
    throw std::invalid_argument("RmsProp::Step: grad/params size differs from the optimiser's");
  }
  if (!(std::isfinite(lr) && lr >= 0.0)) {
    throw std::invalid_argument("RmsProp::Step: lr must be >= 0");
  }
  ++t_;
  const Scalar decay = Scalar(config_.decay);
  s_ = decay * s_ + (Scalar(1) - decay) * grad.cwiseAbs2();
  params.array() -= Scalar(lr) * grad.array() / (s_.array().sqrt() + Scalar(config_.eps));
}

template <typename Scalar>
void RmsProp<Scalar>::Reset() {
  s_.setConstant(Scalar(config_.initial_mean_square));
  t_ = 0;
}

template class RmsProp<float>;
template class RmsProp<double>;

}  // namespace swarm::core::math
