#include "core/learning/bayes_by_backprop.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/math/grad_clip.hpp"
#include "core/math/loss.hpp"

namespace swarm::core::learning {
namespace {

bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

std::vector<int> CheckedSizes(int input_dim, int num_actions, const NetworkTrainingConfig& t,
                              const BayesByBackpropConfig& c) {
  Validate(t);
  Validate(c);
  std::vector<int> sizes{input_dim};
  sizes.insert(sizes.end(), t.hidden_sizes.begin(), t.hidden_sizes.end());
  sizes.push_back(num_actions);
  return sizes;
}

// softplus(rho) = log(1 + e^rho), computed without overflow for large rho.
float Softplus(float rho) { return rho > 20.0f ? rho : std::log1p(std::exp(rho)); }
float Sigmoid(float rho) { return 1.0f / (1.0f + std::exp(-rho)); }

}  // namespace

void Validate(const BayesByBackpropConfig& config) {
  if (!PositiveFinite(config.prior_sigma) || !PositiveFinite(config.initial_sigma) ||
      !PositiveFinite(config.noise_sigma)) {
    throw std::invalid_argument(
        "BayesByBackpropConfig: prior_sigma, initial_sigma and noise_sigma must be finite and > 0");
  }
}

BayesByBackpropNet::BayesByBackpropNet(int input_dim, int num_actions,
                                       const NetworkTrainingConfig& training,
                                       const BayesByBackpropConfig& config, math::Rng& init_rng)
    : training_(training),
      config_(config),
      mean_net_(CheckedSizes(input_dim, num_actions, training, config), training.init, init_rng),
      sample_net_(mean_net_.LayerSizes()),
      optimizer_(math::Adam<float>(training.adam, 2 * mean_net_.NumParams())) {
  const Eigen::Index p = mean_net_.NumParams();
  // Inverse softplus: rho = log(e^s - 1).
  rho_ =
      Eigen::VectorXf::Constant(p, static_cast<float>(std::log(std::expm1(config.initial_sigma))));
  if (training.optimizer == OptimizerKind::kRmsProp) {
    optimizer_ = math::RmsProp<float>(training.rmsprop, 2 * p);
  }
  RefreshSigma();
  x_.resize(input_dim, training.batch_size);
  target_.resize(num_actions, training.batch_size);
  mask_.resize(num_actions, training.batch_size);
  eps_.resize(p);
  packed_.resize(2 * p);
  grad_packed_.resize(2 * p);
}

void BayesByBackpropNet::RefreshSigma() { sigma_ = rho_.unaryExpr(&Softplus); }

void BayesByBackpropNet::SampleInto(math::Rng& rng, math::Mlp<float>* net) const {
  std::normal_distribution<float> normal(0.0f, 1.0f);
  Eigen::VectorXf& theta = net->MutableParams();
  const Eigen::VectorXf& mu = mean_net_.Params();
  for (Eigen::Index i = 0; i < theta.size(); ++i) theta[i] = mu[i] + sigma_[i] * normal(rng);
}

TrainStats BayesByBackpropNet::Train(const BanditHistory& history, math::Rng& rng) {
  TrainStats stats;
  const int n = history.Size();
  if (n == 0) return stats;
  const Eigen::Index p = mean_net_.NumParams();
  const float inv_n = 1.0f / static_cast<float>(n);
  const float inv_prior_var = static_cast<float>(1.0 / (config_.prior_sigma * config_.prior_sigma));
  const float nll_scale =
      static_cast<float>(1.0 / (2.0 * config_.noise_sigma * config_.noise_sigma));
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  if (training_.restart_schedule) schedule_step_ = 0;
  for (int step = 0; step < training_.steps_per_retrain; ++step) {
    mask_.setZero();
    target_.setZero();
    for (int j = 0; j < training_.batch_size; ++j) {
      const int i = pick(rng);
      x_.col(j) = history.Context(i);
      const int a = history.Action(i);
      target_(a, j) = static_cast<float>(history.Reward(i));
      mask_(a, j) = 1.0f;
    }
    // Reparameterisation: one theta per minibatch.
    for (Eigen::Index i = 0; i < p; ++i) eps_[i] = normal(rng);
    sample_net_.MutableParams() = mean_net_.Params() + sigma_.cwiseProduct(eps_);
    sample_net_.Forward(x_, &ws_);
    stats.last_loss =
        nll_scale * math::MaskedMeanSquaredError<float>(ws_.Output(), target_, mask_, &dl_dy_);
    dl_dy_ *= nll_scale;
    sample_net_.Backward(x_, dl_dy_, &ws_, &grad_theta_);
    // Per-observation ELBO gradients (g = dNLL/dtheta, KL divided by N):
    //   dF/dmu = g + mu / (sp^2 N),  dF/drho = (g eps + (s / sp^2 - 1 / s) / N) sigmoid(rho).
    const Eigen::VectorXf& mu = mean_net_.Params();
    grad_packed_.head(p) = grad_theta_ + inv_n * inv_prior_var * mu;
    for (Eigen::Index i = 0; i < p; ++i) {
      const float s = sigma_[i];
      const float dkl_ds = -1.0f / s + s * inv_prior_var;
      grad_packed_[p + i] = (grad_theta_[i] * eps_[i] + inv_n * dkl_ds) * Sigmoid(rho_[i]);
    }
    const double norm = math::ClipByGlobalNorm<float>(grad_packed_, training_.max_grad_norm);
    if (!std::isfinite(norm)) {
      ++stats.nonfinite_steps;
      continue;
    }
    packed_.head(p) = mu;
    packed_.tail(p) = rho_;
    const double lr = math::LearningRate(training_.lr, schedule_step_++);
    std::visit([&](auto& opt) { opt.Step(lr, grad_packed_, packed_); }, optimizer_);
    mean_net_.MutableParams() = packed_.head(p);
    rho_ = packed_.tail(p);
    RefreshSigma();
  }
  return stats;
}

}  // namespace swarm::core::learning
