#include "core/learning/distributional_q_network.hpp"

#include <stdexcept>
#include <string>

#include "core/learning/value_targets.hpp"

namespace swarm::core::learning {
namespace {

std::vector<int> LayerSizes(int obs_dim, int num_actions, const QNetworkConfig& c) {
  Validate(c);
  if (obs_dim < 1 || num_actions < 1) {
    throw std::invalid_argument("DistributionalQNetwork: obs_dim and num_actions must be >= 1");
  }
  return math::MlpLayerSizes(obs_dim, c.hidden_sizes,
                             DistributionalQNetwork::OutputSize(num_actions, c.support.atoms));
}

const math::MlpParams& CheckedParams(const math::MlpParams& p, int num_actions,
                                     const math::CategoricalSupport& support) {
  math::Validate(support);
  if (num_actions < 1 || p.layer_sizes.size() < 3 ||
      p.layer_sizes.back() != DistributionalQNetwork::OutputSize(num_actions, support.atoms)) {
    throw std::invalid_argument("DistributionalQNetwork: parameters need a hidden layer and " +
                                std::to_string(num_actions) + " x " +
                                std::to_string(support.atoms) + " outputs");
  }
  return p;
}

}  // namespace

void Validate(const QNetworkConfig& config) {
  if (config.hidden_sizes.empty()) {
    throw std::invalid_argument("QNetworkConfig: need at least one hidden layer");
  }
  for (int h : config.hidden_sizes) {
    if (h < 1) throw std::invalid_argument("QNetworkConfig: hidden sizes must be >= 1");
  }
  math::Validate(config.support);
}

DistributionalQNetwork::DistributionalQNetwork(int obs_dim, int num_actions,
                                               const QNetworkConfig& config, math::Rng& init_rng)
    : num_actions_(num_actions),
      support_(config.support),
      net_(LayerSizes(obs_dim, num_actions, config), config.init, init_rng) {}

DistributionalQNetwork::DistributionalQNetwork(const math::MlpParams& params, int num_actions,
                                               const math::CategoricalSupport& support)
    : num_actions_(num_actions),
      support_(support),
      net_(CheckedParams(params, num_actions, support)) {}

void DistributionalQNetwork::Forward(const Eigen::Ref<const Eigen::MatrixXf>& x,
                                     QForward* out) const {
  net_.Forward(x, &out->mlp);
  const Eigen::MatrixXf& logits = out->mlp.Output();
  const Eigen::Index batch = logits.cols();
  const int k = support_.atoms;
  out->probs = logits;
  if (out->means.rows() != num_actions_ || out->means.cols() != batch) {
    out->means.resize(num_actions_, batch);
  }
  for (Eigen::Index j = 0; j < batch; ++j) {
    for (int a = 0; a < num_actions_; ++a) {
      math::SoftmaxInPlace(out->probs.col(j).segment(static_cast<Eigen::Index>(a) * k, k));
    }
    math::CategoricalMeans(support_, out->probs.col(j), num_actions_, out->means.col(j));
  }
}

int GreedyAction(const QForward& out, int j) { return GreedyIndex(out.means.col(j)); }

}  // namespace swarm::core::learning
