#include "core/learning/bootstrapped_q_network.hpp"

#include <stdexcept>
#include <string>

namespace swarm::core::learning {

void Validate(const BootstrappedQNetworkConfig& config) {
  if (config.hidden_sizes.size() < 2) {
    throw std::invalid_argument(
        "BootstrappedQNetworkConfig: need at least two hidden layers (a shared torso and each "
        "head's own layer)");
  }
  for (int h : config.hidden_sizes) {
    if (h < 1) throw std::invalid_argument("BootstrappedQNetworkConfig: hidden sizes must be >= 1");
  }
  math::Validate(config.support);
}

BootstrappedQNetwork::BootstrappedQNetwork(int obs_dim, int num_actions, int num_heads,
                                           const BootstrappedQNetworkConfig& config,
                                           math::Rng& init_rng)
    : num_actions_(num_actions),
      num_heads_(num_heads),
      distributional_(config.distributional_head),
      support_(config.support) {
  Validate(config);
  if (obs_dim < 1 || num_actions < 1 || num_heads < 1) {
    throw std::invalid_argument(
        "BootstrappedQNetwork: obs_dim, num_actions and num_heads must be >= 1");
  }
  const std::vector<int>& h = config.hidden_sizes;
  std::vector<int> torso_sizes{obs_dim};
  torso_sizes.insert(torso_sizes.end(), h.begin(), h.end() - 1);
  // The torso's last affine layer is a hidden layer (its ReLU is applied in Forward): it gets
  // the hidden-layer initialisation.
  math::MlpInitConfig torso_init = config.init;
  torso_init.output_bias = config.init.hidden_bias;
  torso_init.output_weight_scale = 1.0;
  const int f = torso_sizes.back();
  parts_.reserve(static_cast<std::size_t>(num_heads + 2));
  parts_.emplace_back(torso_sizes, torso_init, init_rng);
  for (int k = 0; k < num_heads; ++k) {
    parts_.emplace_back(std::vector<int>{f, h.back(), num_actions}, config.init, init_rng);
  }
  if (distributional_) {
    parts_.emplace_back(std::vector<int>{f, h.back(), num_actions * support_.atoms}, config.init,
                        init_rng);
  }
}

void BootstrappedQNetwork::Forward(const Eigen::Ref<const Eigen::MatrixXf>& x,
                                   BootstrappedForward* out) const {
  parts_.front().Forward(x, &out->torso);
  out->features = out->torso.Output().cwiseMax(0.0f);
  out->heads.resize(static_cast<std::size_t>(num_heads_));
  for (int k = 0; k < num_heads_; ++k) {
    Part(HeadPart(k)).Forward(out->features, &out->heads[static_cast<std::size_t>(k)]);
  }
  if (!distributional_) return;
  parts_.back().Forward(out->features, &out->distributional);
  out->probs = out->distributional.Output();
  const int atoms = support_.atoms;
  for (Eigen::Index j = 0; j < out->probs.cols(); ++j) {
    for (int a = 0; a < num_actions_; ++a) {
      math::SoftmaxInPlace(out->probs.col(j).segment(static_cast<Eigen::Index>(a) * atoms, atoms));
    }
  }
}

void BootstrappedQNetwork::Backward(const Eigen::Ref<const Eigen::MatrixXf>& x,
                                    const Eigen::Ref<const Eigen::MatrixXf>& dl_dq,
                                    const Eigen::Ref<const Eigen::MatrixXf>& dl_dlogits,
                                    BootstrappedForward* out,
                                    std::vector<Eigen::VectorXf>* grads) const {
  const Eigen::Index batch = out->features.cols();
  if (dl_dq.rows() != static_cast<Eigen::Index>(num_heads_) * num_actions_ ||
      dl_dq.cols() != batch ||
      (distributional_ &&
       (dl_dlogits.rows() != num_actions_ * support_.atoms || dl_dlogits.cols() != batch))) {
    throw std::invalid_argument("BootstrappedQNetwork::Backward: gradient shape " +
                                std::to_string(dl_dq.rows()) + " x " +
                                std::to_string(dl_dq.cols()) + " does not fit the last Forward");
  }
  grads->resize(parts_.size());
  out->dl_df.setZero(out->features.rows(), batch);
  for (int k = 0; k < num_heads_; ++k) {
    Part(HeadPart(k))
        .Backward(out->features, dl_dq.middleRows(k * num_actions_, num_actions_),
                  &out->heads[static_cast<std::size_t>(k)],
                  &(*grads)[static_cast<std::size_t>(HeadPart(k))], &out->head_dl_df);
    out->dl_df += out->head_dl_df;
  }
  if (distributional_) {
    parts_.back().Backward(out->features, dl_dlogits, &out->distributional, &grads->back(),
                           &out->head_dl_df);
    out->dl_df += out->head_dl_df;
  }
  // Through the torso's last ReLU: f = max(z, 0) passes gradient where f > 0.
  out->dl_df = (out->features.array() > 0.0f).select(out->dl_df, 0.0f);
  parts_.front().Backward(x, out->dl_df, &out->torso, &grads->front());
}

void EnsembleStatistics(const Eigen::Ref<const Eigen::MatrixXf>& values, Eigen::VectorXd* mean,
                        Eigen::VectorXd* variance) {
  if (values.size() == 0) throw std::invalid_argument("EnsembleStatistics: no values");
  const Eigen::Index actions = values.rows();
  const double inv_k = 1.0 / static_cast<double>(values.cols());
  mean->resize(actions);
  variance->resize(actions);
  for (Eigen::Index a = 0; a < actions; ++a) {
    const double m = values.row(a).cast<double>().sum() * inv_k;
    (*mean)[a] = m;
    (*variance)[a] = (values.row(a).cast<double>().array() - m).square().sum() * inv_k;
  }
}

void GatherHeadValues(const BootstrappedForward& out, int j, Eigen::MatrixXf* values) {
  const auto heads = static_cast<Eigen::Index>(out.heads.size());
  const Eigen::Index actions = heads > 0 ? out.heads.front().Output().rows() : 0;
  values->resize(actions, heads);
  for (Eigen::Index k = 0; k < heads; ++k) values->col(k) = out.HeadValues(static_cast<int>(k), j);
}

}  // namespace swarm::core::learning
