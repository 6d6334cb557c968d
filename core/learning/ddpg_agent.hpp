#pragma once
/// DDPG (Lillicrap et al. 2016) and the paper's Bayesian DDPG (BDDPG, §V-C) for a box action
/// a in [low, high]^m, one implementation; BDDPG is DdpgConfig::bayesian = true.
///
/// Networks (core/math/mlp.hpp, ReLU hidden layers, column-major batches):
///   actor  mu(x) = c + h tanh(y(x)),  y: obs_dim -> hidden... -> m,  c = (high+low)/2,
///          h = (high-low)/2, so every action lies in the box;
///   critic Q(x, a): (obs_dim + m) -> hidden... -> 1, input [x; a] stacked.
/// Each has a target copy that follows by soft (Polyak) updates theta' <- tau theta + (1-tau)
/// theta'. One train step on a uniform minibatch of B transitions from the replay ring:
///   critic: minimise (1/2B) sum (Q(x,a) - y)^2, y = r + gamma^steps (1 - terminal) Q'(x', mu'(x'));
///   actor:  ascend (1/B) sum Q_w(x, mu(x)), the gradient dQ/da passed back through the critic
///           (Mlp::Backward's input gradient, the action rows of [x; a]).
/// DDPG uses Q_w = Q. BDDPG keeps a Normal-Inverse-Gamma Bayesian linear regression
/// (core/math/bayes_linreg.hpp) of the Bellman target y on the critic's last hidden features
/// phi(x, a); the posterior is refit from scratch on the most recent replay transitions every
/// refit_interval environment steps, and a weight vector w drawn from it (every draw_interval
/// train steps, and after every refit) replaces the critic's output layer (bias 0) in the actor
/// update: Q_w(x, a) = w' phi(x, a), a Thompson-sampled critic for the policy gradient.
/// Exploration (both): Gaussian action noise N(0, (sigma(t) h)^2) per action entry, sigma
/// annealed linearly from noise_start to noise_end over noise_anneal_steps environment steps, then
/// clipped to the box. Everything random draws from the Rng the caller passes.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/learning/replay_buffer.hpp"
#include "core/math/adam.hpp"
#include "core/math/bayes_linreg.hpp"
#include "core/math/lr_schedule.hpp"
#include "core/math/mlp.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// Defaults: the paper's networks (two hidden layers of 64, Adam 1e-3 -> 1e-5, batch 32, §VII-B/C);
/// tau, discount and noise as Lillicrap et al. / common DDPG practice.
struct DdpgConfig {
  std::vector<int> hidden_sizes{64, 64};
  double discount{0.99};
  int batch_size{32};
  int replay_capacity{100000};
  /// Learning rates of actor and critic, by optimiser step.
  math::LrSchedule actor_lr{math::ExponentialDecayLr{1e-3, 1e-5, 100000}};
  math::LrSchedule critic_lr{math::ExponentialDecayLr{1e-3, 1e-5, 100000}};
  math::AdamConfig adam{};
  /// Soft target update rate, in (0, 1].
  double tau{0.005};
  /// Transitions stored before the first train step (>= batch_size); actions before it are
  /// uniform in the box.
  int learning_starts{1000};
  /// Noise standard deviation as a fraction of the half-width h, annealed start -> end.
  double noise_start{0.3};
  double noise_end{0.05};
  std::int64_t noise_anneal_steps{50000};
  /// BDDPG: Thompson-sampled BLR critic layer for the actor gradient.
  bool bayesian{false};
  /// Posterior prior (dim is overwritten by the feature dimension).
  math::BayesLinRegConfig prior{1, 1.0, 6.0, 6.0};
  /// Environment steps between posterior refits (>= 1) and the number of most recent replay
  /// transitions each refit uses (>= 1).
  int refit_interval{1000};
  int refit_samples{5000};
  /// BDDPG: train steps a critic draw is held for (>= 1; 1 = a fresh draw before every actor
  /// update, the first implementation). A refit always invalidates the draw.
  int draw_interval{1};
  /// BDDPG: the covariance of the draw (core/math/bayes_linreg.hpp PosteriorScale).
  math::PosteriorScale draw_scale{math::PosteriorScale::kNoiseScaled};
};

/// Throws std::invalid_argument if a field is out of the documented range.
void Validate(const DdpgConfig& config);

class DdpgAgent {
 public:
  /// obs_dim >= 1, action_dim >= 1, low < high (finite). Networks are initialised from init_rng.
  DdpgAgent(int obs_dim, int action_dim, double action_low, double action_high,
            const DdpgConfig& config, math::Rng& init_rng);

  /// Deterministic policy mu(x) (action_dim x 1), in the box.
  Eigen::VectorXd Greedy(const Eigen::Ref<const Eigen::VectorXf>& obs);
  /// Exploratory action: uniform before learning_starts, then mu(x) + annealed Gaussian noise,
  /// clipped to the box. Counts one environment step for the noise schedule.
  Eigen::VectorXd Act(const Eigen::Ref<const Eigen::VectorXf>& obs, math::Rng& rng);

  /// Stores a transition and, once learning_starts transitions are stored, runs one train step
  /// (and, for BDDPG, the periodic posterior refit). rng drives minibatches and weight samples.
  void Observe(const Eigen::Ref<const Eigen::VectorXf>& obs,
               const Eigen::Ref<const Eigen::VectorXd>& action, double reward,
               const Eigen::Ref<const Eigen::VectorXf>& next_obs, bool terminal, math::Rng& rng);

  /// Current noise standard deviation (fraction of h).
  double NoiseScale() const;

  const math::Mlp<float>& Actor() const { return actor_; }
  const math::Mlp<float>& Critic() const { return critic_; }
  /// The BDDPG posterior (prior until the first refit; unused by DDPG).
  const math::BayesLinReg& Posterior() const { return posterior_; }
  /// Q(x, a) of the critic network, one sample.
  double CriticValue(const Eigen::Ref<const Eigen::VectorXf>& obs,
                     const Eigen::Ref<const Eigen::VectorXd>& action);
  /// dQ_w/da at (x, a) (action_dim x 1) through `critic`, by Mlp::Backward's input gradient.
  static Eigen::VectorXd ActionGradient(const math::Mlp<float>& critic,
                                        const Eigen::Ref<const Eigen::VectorXf>& obs,
                                        const Eigen::Ref<const Eigen::VectorXd>& action);
  /// Train steps taken and refits done.
  std::int64_t TrainSteps() const { return train_steps_; }
  int Refits() const { return refits_; }
  /// BDDPG: the critic draw the last actor update used (empty before the first).
  const Eigen::VectorXd& CriticDraw() const { return weight_sample_; }
  /// Train steps whose gradient was not finite (skipped).
  int NonfiniteSteps() const { return nonfinite_steps_; }
  /// Posterior refit from the most recent refit_samples transitions (what Observe runs every
  /// refit_interval steps for BDDPG).
  void RefitPosterior();

 private:
  void TrainStep(math::Rng& rng);
  // Bellman targets of the stored slots (B columns of the batch buffers).
  void ComputeTargets(const std::vector<int>& slots, Eigen::VectorXf* targets);
  void FillBatch(const std::vector<int>& slots);
  // Rescales actor outputs y (m x B) into the box: c + h tanh(y).
  Eigen::MatrixXf Squash(const Eigen::MatrixXf& y) const;

  DdpgConfig config_;
  int obs_dim_;
  int action_dim_;
  double center_;
  double half_width_;
  math::Mlp<float> actor_;
  math::Mlp<float> critic_;
  math::Mlp<float> target_actor_;
  math::Mlp<float> target_critic_;
  math::Mlp<float> sampled_critic_;  // critic with the BLR sample as output layer (BDDPG)
  math::Adam<float> actor_adam_;
  math::Adam<float> critic_adam_;
  ReplayBuffer replay_;
  Eigen::MatrixXf actions_;  // action_dim x capacity, by replay slot
  math::BayesLinReg posterior_;
  std::int64_t env_steps_{0};
  std::int64_t train_steps_{0};
  int refits_{0};
  int steps_since_draw_{0};
  bool draw_valid_{false};  // weight_sample_ is a draw of the current posterior
  int nonfinite_steps_{0};
  // Reused buffers.
  math::MlpWorkspace<float> actor_ws_, critic_ws_, target_actor_ws_, target_critic_ws_;
  Eigen::MatrixXf obs_batch_, next_obs_batch_, critic_in_, next_critic_in_;
  Eigen::VectorXf rewards_, discounts_;
  Eigen::VectorXf actor_grad_, critic_grad_, unused_grad_;
  Eigen::MatrixXf dl_dx_;
  Eigen::VectorXd weight_sample_;
  std::vector<int> slots_;
};

}  // namespace swarm::core::learning
