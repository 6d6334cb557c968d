#include "core/learning/bnl_model.hpp"

#include <stdexcept>

namespace swarm::core::learning {
namespace {

math::BayesLinRegConfig PriorFor(const BnlModelConfig& c) {
  math::BayesLinRegConfig prior = c.prior;
  prior.dim = c.network.hidden_sizes.empty() ? 1 : c.network.hidden_sizes.back();
  return prior;
}

const BnlModelConfig& Validated(const BnlModelConfig& c) {
  Validate(c);
  return c;
}

}  // namespace

void Validate(const BnlModelConfig& config) {
  Validate(config.network);
  if (config.nn_update_interval < 1 || config.blr_update_interval < 1) {
    throw std::invalid_argument("BnlModelConfig: update intervals must be >= 1");
  }
}

BnlModel::BnlModel(int context_dim, int num_actions, const BnlModelConfig& config,
                   math::Rng& init_rng, int reserve)
    : config_(Validated(config)),
      network_(context_dim, num_actions, config.network, init_rng),
      arms_(static_cast<std::size_t>(num_actions), math::BayesLinReg(PriorFor(config))),
      history_(context_dim, num_actions, reserve) {}

const Eigen::VectorXd& BnlModel::Features(const Eigen::Ref<const Eigen::VectorXf>& x) {
  network_.Forward(x, &single_ws_);
  phi_ = single_ws_.Features().col(0).cast<double>();
  return phi_;
}

void BnlModel::Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
                       math::Rng& rng, const Eigen::VectorXd* phi) {
  history_.Append(x, action, reward);
  const int n = history_.Size();
  if (n % config_.nn_update_interval == 0) {
    // The refit covers every stored observation, the queued ones included.
    pending_.clear();
    Retrain(rng);
    return;
  }
  if (config_.blr_update_interval == 1) {
    arms_[static_cast<std::size_t>(action)].Update(phi != nullptr ? *phi : Features(x), reward);
    return;
  }
  pending_.push_back(n - 1);
  if (n % config_.blr_update_interval == 0) FlushPending();
}

void BnlModel::FlushPending() {
  // The network has not changed since these observations were queued, so their features now
  // equal the features at decision time.
  for (int i : pending_) {
    arms_[static_cast<std::size_t>(history_.Action(i))].Update(Features(history_.Context(i)),
                                                               history_.Reward(i));
  }
  pending_.clear();
}

void BnlModel::Retrain(math::Rng& rng) {
  nonfinite_steps_ += network_.Train(history_, {}, rng).nonfinite_steps;
  RefitPosteriors();
}

void BnlModel::RefitPosteriors() {
  const int n = history_.Size();
  const int d = FeatureDim();
  if (n == 0) {
    for (math::BayesLinReg& arm : arms_) arm.Reset();
    return;
  }
  network_.ForwardHistory(history_, &all_ws_);
  const Eigen::MatrixXf& features = all_ws_.Features();
  for (std::size_t a = 0; a < arms_.size(); ++a) {
    int count = 0;
    for (int i = 0; i < n; ++i) count += history_.Action(i) == static_cast<int>(a) ? 1 : 0;
    arm_phi_.resize(d, count);
    arm_y_.resize(count);
    int k = 0;
    for (int i = 0; i < n; ++i) {
      if (history_.Action(i) != static_cast<int>(a)) continue;
      arm_phi_.col(k) = features.col(i).cast<double>();
      arm_y_[k] = history_.Reward(i);
      ++k;
    }
    arms_[a].Refit(arm_phi_, arm_y_);
  }
}

int BnlModel::DeadFeatureUnits() const { return learning::DeadFeatureUnits(network_, history_); }

}  // namespace swarm::core::learning
