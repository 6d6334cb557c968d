#include "core/learning/ddpg_agent.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "core/learning/value_targets.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::learning {
namespace {

math::MlpInitConfig ActorInit() {
  math::MlpInitConfig init;
  init.output_weight_scale = 0.1;  // start near the box centre, tanh unsaturated
  return init;
}

void SoftUpdate(const math::Mlp<float>& source, double tau, math::Mlp<float>* target) {
  const float t = static_cast<float>(tau);
  target->MutableParams() = t * source.Params() + (1.0F - t) * target->Params();
}

}  // namespace

void Validate(const DdpgConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("ddpg: " + what); };
  if (c.hidden_sizes.empty()) fail("needs at least one hidden layer");
  for (int h : c.hidden_sizes) {
    if (h < 1) fail("hidden sizes must be >= 1");
  }
  if (!(c.discount >= 0.0 && c.discount <= 1.0)) fail("discount must be in [0, 1]");
  if (c.batch_size < 1) fail("batch_size must be >= 1");
  if (c.replay_capacity < c.batch_size) fail("replay_capacity must be >= batch_size");
  math::Validate(c.actor_lr);
  math::Validate(c.critic_lr);
  if (!(c.tau > 0.0 && c.tau <= 1.0)) fail("tau must be in (0, 1]");
  if (c.learning_starts < c.batch_size) fail("learning_starts must be >= batch_size");
  if (!(c.noise_start >= 0.0 && c.noise_end >= 0.0 && std::isfinite(c.noise_start) &&
        std::isfinite(c.noise_end))) {
    fail("noise scales must be finite and >= 0");
  }
  if (c.noise_anneal_steps < 1) fail("noise_anneal_steps must be >= 1");
  if (c.refit_interval < 1) fail("refit_interval must be >= 1");
  if (c.refit_samples < 1) fail("refit_samples must be >= 1");
  if (c.draw_interval < 1) fail("draw_interval must be >= 1");
}

DdpgAgent::DdpgAgent(int obs_dim, int action_dim, double action_low, double action_high,
                     const DdpgConfig& config, math::Rng& init_rng)
    : config_(config),
      obs_dim_(obs_dim),
      action_dim_(action_dim),
      center_(0.5 * (action_high + action_low)),
      half_width_(0.5 * (action_high - action_low)),
      actor_(math::MlpLayerSizes(obs_dim, config.hidden_sizes, action_dim), ActorInit(),
             init_rng),
      critic_(math::MlpLayerSizes(obs_dim + action_dim, config.hidden_sizes, 1),
              math::MlpInitConfig{}, init_rng),
      target_actor_(actor_),
      target_critic_(critic_),
      sampled_critic_(critic_),
      actor_adam_(config.adam, actor_.NumParams()),
      critic_adam_(config.adam, critic_.NumParams()),
      replay_(obs_dim, config.replay_capacity),
      actions_(action_dim, config.replay_capacity),
      posterior_([&] {
        math::BayesLinRegConfig p = config.prior;
        p.dim = config.hidden_sizes.empty() ? 1 : config.hidden_sizes.back();
        return p;
      }()) {
  Validate(config_);
  if (obs_dim < 1 || action_dim < 1) throw std::invalid_argument("ddpg: dimensions must be >= 1");
  if (!(std::isfinite(action_low) && std::isfinite(action_high) && action_low < action_high)) {
    throw std::invalid_argument("ddpg: the action box needs finite low < high");
  }
}

double DdpgAgent::NoiseScale() const {
  const double f =
      std::min(1.0, static_cast<double>(env_steps_) / static_cast<double>(config_.noise_anneal_steps));
  return config_.noise_start + (config_.noise_end - config_.noise_start) * f;
}

Eigen::MatrixXf DdpgAgent::Squash(const Eigen::MatrixXf& y) const {
  return (static_cast<float>(center_) +
          static_cast<float>(half_width_) * y.array().tanh()).matrix();
}

Eigen::VectorXd DdpgAgent::Greedy(const Eigen::Ref<const Eigen::VectorXf>& obs) {
  actor_.Forward(obs, &actor_ws_);
  return Squash(actor_ws_.Output()).col(0).cast<double>();
}

Eigen::VectorXd DdpgAgent::Act(const Eigen::Ref<const Eigen::VectorXf>& obs, math::Rng& rng) {
  const double low = center_ - half_width_;
  const double high = center_ + half_width_;
  Eigen::VectorXd a(action_dim_);
  if (replay_.Size() < config_.learning_starts) {
    for (int i = 0; i < action_dim_; ++i) a(i) = math::SampleUniform(low, high, rng);
  } else {
    a = Greedy(obs);
    Eigen::VectorXd z(action_dim_);
    math::FillStandardNormal(rng, z);
    a += NoiseScale() * half_width_ * z;
    a = a.cwiseMax(low).cwiseMin(high);
  }
  ++env_steps_;
  return a;
}

double DdpgAgent::CriticValue(const Eigen::Ref<const Eigen::VectorXf>& obs,
                              const Eigen::Ref<const Eigen::VectorXd>& action) {
  Eigen::VectorXf in(obs_dim_ + action_dim_);
  in << obs, action.cast<float>();
  critic_.Forward(in, &critic_ws_);
  return critic_ws_.Output()(0, 0);
}

Eigen::VectorXd DdpgAgent::ActionGradient(const math::Mlp<float>& critic,
                                          const Eigen::Ref<const Eigen::VectorXf>& obs,
                                          const Eigen::Ref<const Eigen::VectorXd>& action) {
  const int m = static_cast<int>(action.size());
  Eigen::MatrixXf in(obs.size() + m, 1);
  in << obs, action.cast<float>();
  math::MlpWorkspace<float> ws;
  critic.Forward(in, &ws);
  Eigen::VectorXf grad;
  Eigen::MatrixXf dl_dx;
  critic.Backward(in, Eigen::MatrixXf::Ones(1, 1), &ws, &grad, &dl_dx);
  return dl_dx.bottomRows(m).col(0).cast<double>();
}

void DdpgAgent::Observe(const Eigen::Ref<const Eigen::VectorXf>& obs,
                        const Eigen::Ref<const Eigen::VectorXd>& action, double reward,
                        const Eigen::Ref<const Eigen::VectorXf>& next_obs, bool terminal,
                        math::Rng& rng) {
  if (action.size() != action_dim_ || !action.allFinite()) {
    throw std::invalid_argument("ddpg: action must be finite with action_dim entries");
  }
  Transition t;
  t.obs = obs;
  t.next_obs = next_obs;
  t.reward = reward;
  t.terminal = terminal;
  replay_.Add(t);
  actions_.col(replay_.SlotOfAge(0)) = action.cast<float>();
  if (replay_.Size() < config_.learning_starts) return;
  if (config_.bayesian &&
      (refits_ == 0 || replay_.TotalAdded() % config_.refit_interval == 0)) {
    RefitPosterior();
  }
  TrainStep(rng);
}

void DdpgAgent::FillBatch(const std::vector<int>& slots) {
  const Eigen::Index b = static_cast<Eigen::Index>(slots.size());
  obs_batch_.resize(obs_dim_, b);
  next_obs_batch_.resize(obs_dim_, b);
  critic_in_.resize(obs_dim_ + action_dim_, b);
  rewards_.resize(b);
  discounts_.resize(b);
  for (Eigen::Index j = 0; j < b; ++j) {
    const int s = slots[static_cast<std::size_t>(j)];
    obs_batch_.col(j) = replay_.Obs(s);
    next_obs_batch_.col(j) = replay_.NextObs(s);
    critic_in_.col(j) << replay_.Obs(s), actions_.col(s);
    rewards_(j) = static_cast<float>(replay_.Reward(s));
    discounts_(j) = static_cast<float>(
        BootstrapDiscount(config_.discount, replay_.Steps(s), replay_.Terminal(s)));
  }
}

void DdpgAgent::ComputeTargets(const std::vector<int>& slots, Eigen::VectorXf* targets) {
  FillBatch(slots);
  target_actor_.Forward(next_obs_batch_, &target_actor_ws_);
  next_critic_in_.resize(obs_dim_ + action_dim_, next_obs_batch_.cols());
  next_critic_in_.topRows(obs_dim_) = next_obs_batch_;
  next_critic_in_.bottomRows(action_dim_) = Squash(target_actor_ws_.Output());
  target_critic_.Forward(next_critic_in_, &target_critic_ws_);
  *targets = rewards_ + discounts_.cwiseProduct(target_critic_ws_.Output().row(0).transpose());
}

void DdpgAgent::TrainStep(math::Rng& rng) {
  const int b = config_.batch_size;
  slots_.resize(static_cast<std::size_t>(b));
  for (int& s : slots_) s = replay_.SampleSlot(rng);
  Eigen::VectorXf targets;
  ComputeTargets(slots_, &targets);

  // Critic: mean squared Bellman error.
  critic_.Forward(critic_in_, &critic_ws_);
  const Eigen::MatrixXf dl_dq =
      (critic_ws_.Output().row(0) - targets.transpose()) / static_cast<float>(b);
  critic_.Backward(critic_in_, dl_dq, &critic_ws_, &critic_grad_);

  // Actor: ascend Q_w(x, mu(x)); Q_w is the critic or, for BDDPG, the critic with a posterior
  // sample as output layer.
  actor_.Forward(obs_batch_, &actor_ws_);
  const Eigen::MatrixXf pre = actor_ws_.Output();
  Eigen::MatrixXf policy_in(obs_dim_ + action_dim_, b);
  policy_in.topRows(obs_dim_) = obs_batch_;
  policy_in.bottomRows(action_dim_) = Squash(pre);
  const math::Mlp<float>* q = &critic_;
  if (config_.bayesian) {
    sampled_critic_.MutableParams() = critic_.Params();
    if (!draw_valid_ || steps_since_draw_ >= config_.draw_interval) {
      posterior_.SampleWeights(rng, config_.draw_scale, &weight_sample_);
      draw_valid_ = true;
      steps_since_draw_ = 0;
    }
    ++steps_since_draw_;
    const int last = sampled_critic_.NumLayers();
    sampled_critic_.MutableWeight(last) = weight_sample_.cast<float>().transpose();
    sampled_critic_.MutableBias(last).setZero();
    q = &sampled_critic_;
  }
  math::MlpWorkspace<float>& q_ws = target_critic_ws_;  // free after the targets
  q->Forward(policy_in, &q_ws);
  q->Backward(policy_in, Eigen::MatrixXf::Constant(1, b, -1.0F / static_cast<float>(b)), &q_ws,
              &unused_grad_, &dl_dx_);
  const Eigen::MatrixXf dl_dy =
      (dl_dx_.bottomRows(action_dim_).array() * static_cast<float>(half_width_) *
       (1.0F - pre.array().tanh().square()))
          .matrix();
  actor_.Backward(obs_batch_, dl_dy, &actor_ws_, &actor_grad_);

  if (!critic_grad_.allFinite() || !actor_grad_.allFinite()) {
    ++nonfinite_steps_;
    return;
  }
  critic_adam_.Step(math::LearningRate(config_.critic_lr, train_steps_), critic_grad_,
                    critic_.MutableParams());
  actor_adam_.Step(math::LearningRate(config_.actor_lr, train_steps_), actor_grad_,
                   actor_.MutableParams());
  ++train_steps_;
  SoftUpdate(critic_, config_.tau, &target_critic_);
  SoftUpdate(actor_, config_.tau, &target_actor_);
}

void DdpgAgent::RefitPosterior() {
  const int n = std::min(config_.refit_samples, replay_.Size());
  std::vector<int> slots(static_cast<std::size_t>(n));
  for (int age = 0; age < n; ++age) slots[static_cast<std::size_t>(age)] = replay_.SlotOfAge(age);
  Eigen::VectorXf targets;
  ComputeTargets(slots, &targets);
  math::MlpWorkspace<float> ws;
  critic_.Forward(critic_in_, &ws);
  posterior_.Refit(ws.Features().cast<double>(), targets.cast<double>());
  ++refits_;
  draw_valid_ = false;
}

}  // namespace swarm::core::learning
