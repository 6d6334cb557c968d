#pragma once
/// Bayes by Backprop (Blundell et al. 2015) for the BNN-TS baseline (paper §VII-A): a ReLU
/// network whose every parameter theta_i has a mean-field Gaussian posterior
/// q(theta_i) = N(mu_i, s_i^2), s_i = softplus(rho_i), trained by minimising the negative ELBO
///   F = E_q[ -log p(D | theta) ] + KL(q || p),  prior p(theta_i) = N(0, prior_sigma^2),
/// with the reparameterisation theta = mu + s * eps, eps ~ N(0, I) (one draw per minibatch) and
/// the Gaussian likelihood r ~ N(f_a(x; theta), noise_sigma^2) on the reward of the action taken.
/// Per observation the minibatch loss is  mean_batch[(f_a - r)^2 / (2 noise^2)] + KL / N.
/// The deterministic forward/backward pass at a sampled theta is math::Mlp's.

#include <Eigen/Core>
#include <cstdint>
#include <variant>
#include <vector>

#include "core/learning/bandit_history.hpp"
#include "core/learning/reward_network.hpp"
#include "core/math/adam.hpp"
#include "core/math/mlp.hpp"
#include "core/math/rmsprop.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// Variational parameters specific to the baseline (the optimiser, learning rate, batch and
/// schedule come from the shared NetworkTrainingConfig).
struct BayesByBackpropConfig {
  /// Standard deviation of the zero-mean Gaussian prior on every parameter (> 0).
  double prior_sigma{1.0};
  /// Posterior standard deviation s_i at initialisation (> 0); the means start as the shared
  /// network initialisation. Chosen on tuning seeds: with 0.01 the ELBO prunes about half of the
  /// hidden units (they turn off on every context, the known mean-field "variational pruning"),
  /// with 0.001 one or two die and the regret is similar (docs/results/bandit.md).
  double initial_sigma{0.001};
  /// Likelihood noise standard deviation (> 0); the Mushroom reward noise is 1.
  double noise_sigma{1.0};
};

/// Throws std::invalid_argument if a field is not finite and > 0.
void Validate(const BayesByBackpropConfig& config);

class BayesByBackpropNet {
 public:
  /// Network input_dim -> hidden -> num_actions. Throws std::invalid_argument on bad config.
  BayesByBackpropNet(int input_dim, int num_actions, const NetworkTrainingConfig& training,
                     const BayesByBackpropConfig& config, math::Rng& init_rng);

  /// Writes one posterior draw theta = mu + s * eps into *net (which must have this shape).
  void SampleInto(math::Rng& rng, math::Mlp<float>* net) const;

  /// training.steps_per_retrain minibatch steps on the negative ELBO over all of `history`
  /// (N = history.Size()). Does nothing without data.
  TrainStats Train(const BanditHistory& history, math::Rng& rng);

  /// The network at the posterior means (for diagnostics).
  const math::Mlp<float>& MeanNet() const { return mean_net_; }
  /// Posterior standard deviations s (flat Mlp layout).
  const Eigen::VectorXf& Sigma() const { return sigma_; }

 private:
  void RefreshSigma();

  NetworkTrainingConfig training_;
  BayesByBackpropConfig config_;
  math::Mlp<float> mean_net_;    // holds mu; its parameter vector is the first half of the step
  math::Mlp<float> sample_net_;  // theta during training
  Eigen::VectorXf rho_;
  Eigen::VectorXf sigma_;
  std::variant<math::Adam<float>, math::RmsProp<float>> optimizer_;  // over [mu; rho]
  std::int64_t schedule_step_{0};
  // Buffers, sized once.
  Eigen::VectorXf eps_;
  Eigen::VectorXf packed_;  // [mu; rho]
  Eigen::VectorXf grad_theta_;
  Eigen::VectorXf grad_packed_;
  math::MlpWorkspace<float> ws_;
  Eigen::MatrixXf x_;
  Eigen::MatrixXf target_;
  Eigen::MatrixXf mask_;
  Eigen::MatrixXf dl_dy_;
};

}  // namespace swarm::core::learning
