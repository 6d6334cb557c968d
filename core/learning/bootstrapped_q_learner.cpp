#include "core/learning/bootstrapped_q_learner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/learning/value_targets.hpp"

namespace swarm::core::learning {
namespace {

const BootstrappedQLearnerConfig& Validated(const BootstrappedQLearnerConfig& c) {
  Validate(c);
  return c;
}

// Huber loss of a TD error e and its derivative (Mnih et al. 2015).
double Huber(double e, double delta, double* derivative) {
  if (std::abs(e) <= delta) {
    *derivative = e;
    return 0.5 * e * e;
  }
  *derivative = e > 0.0 ? delta : -delta;
  return delta * (std::abs(e) - 0.5 * delta);
}

}  // namespace

void Validate(const BootstrappedQLearnerConfig& c) {
  Validate(c.network);
  Validate(c.bootstrap);
  if (!(c.discount >= 0.0 && c.discount <= 1.0)) {
    throw std::invalid_argument("BootstrappedQLearnerConfig: discount must be in [0, 1]");
  }
  if (c.batch_size < 1 || c.replay_capacity < 1) {
    throw std::invalid_argument(
        "BootstrappedQLearnerConfig: batch_size and replay_capacity must be >= 1");
  }
  if (!std::isfinite(c.max_grad_norm) || c.max_grad_norm <= 0.0 || !std::isfinite(c.huber_delta) ||
      c.huber_delta <= 0.0) {
    throw std::invalid_argument(
        "BootstrappedQLearnerConfig: max_grad_norm and huber_delta must be finite and > 0");
  }
  math::Validate(c.lr);
}

BootstrappedQLearner::BootstrappedQLearner(int obs_dim, int num_actions,
                                           const BootstrappedQLearnerConfig& config,
                                           math::Rng& init_rng)
    : config_(Validated(config)),
      online_(obs_dim, num_actions, config.bootstrap.num_models, config.network, init_rng),
      target_(online_),
      replay_(obs_dim, config.replay_capacity),
      masks_(Eigen::MatrixXf::Zero(config.bootstrap.num_models, config.replay_capacity)) {
  for (int i = 0; i < online_.NumParts(); ++i) {
    adam_.emplace_back(config.adam, online_.Part(i).NumParams());
  }
  const int batch = config.batch_size;
  slots_.resize(static_cast<std::size_t>(batch));
  x_.resize(obs_dim, batch);
  next_x_.resize(obs_dim, batch);
  discounts_.resize(batch);
  next_values_.resize(num_actions);
  dl_dq_.resize(static_cast<Eigen::Index>(NumHeads()) * num_actions, batch);
  dl_dlogits_.resize(
      online_.HasDistributionalHead() ? num_actions * config.network.support.atoms : 0, batch);
}

void BootstrappedQLearner::Add(const Transition& t, math::Rng& mask_rng) {
  DrawBootstrapMask(config_.bootstrap, mask_rng, &mask_);
  Add(t, mask_);
}

void BootstrappedQLearner::Add(const Transition& t, const Eigen::Ref<const Eigen::VectorXf>& mask) {
  if (t.action >= NumActions()) {
    throw std::invalid_argument("BootstrappedQLearner::Add: action " + std::to_string(t.action) +
                                " out of range (|A| = " + std::to_string(NumActions()) + ")");
  }
  if (mask.size() != NumHeads() || !mask.allFinite() || (mask.array() < 0.0f).any()) {
    throw std::invalid_argument("BootstrappedQLearner::Add: the mask needs " +
                                std::to_string(NumHeads()) + " finite weights >= 0");
  }
  replay_.Add(t);
  masks_.col(replay_.SlotOfAge(0)) = mask;
}

double BootstrappedQLearner::HeadLosses() {
  const int batch = config_.batch_size;
  const int actions = NumActions();
  const int heads = NumHeads();
  const double scale = 1.0 / (static_cast<double>(batch) * heads);
  dl_dq_.setZero();
  double loss = 0.0;
  for (int j = 0; j < batch; ++j) {
    const int slot = slots_[static_cast<std::size_t>(j)];
    const int a = replay_.Action(slot);
    for (int k = 0; k < heads; ++k) {
      const double w = masks_(k, slot);
      if (w == 0.0) continue;  // outside head k's bootstrap sample
      next_values_ = target_forward_.HeadValues(k, j).cast<double>();
      const double y = MeanBellmanTarget(replay_.Reward(slot), discounts_[j], next_values_);
      double derivative = 0.0;
      loss += w * Huber(online_forward_.HeadValues(k, j)[a] - y, config_.huber_delta, &derivative) *
              scale;
      dl_dq_(static_cast<Eigen::Index>(k) * actions + a, j) =
          static_cast<float>(w * derivative * scale);
    }
  }
  return loss;
}

double BootstrappedQLearner::DistributionalLoss() {
  const int batch = config_.batch_size;
  const int actions = NumActions();
  const math::CategoricalSupport& support = online_.Support();
  const int atoms = support.atoms;
  const float inv_batch = 1.0f / static_cast<float>(batch);
  dl_dlogits_.setZero();
  double loss = 0.0;
  for (int j = 0; j < batch; ++j) {
    const int slot = slots_[static_cast<std::size_t>(j)];
    // Eq. 5-6 (value_targets.hpp): a' greedy under the target C51 means; the cross-entropy of
    // the taken action's distribution against the projected r + gamma^n Z^-(x', a').
    for (int a = 0; a < actions; ++a) {
      next_values_[a] = math::CategoricalMean(support, target_.Probs(target_forward_, a, j));
    }
    const int a_next = GreedyIndex(next_values_);
    const Eigen::Index row = static_cast<Eigen::Index>(replay_.Action(slot)) * atoms;
    loss += C51Loss(support, replay_.Reward(slot), discounts_[j],
                    target_.Probs(target_forward_, a_next, j),
                    online_forward_.distributional.Output().col(j).segment(row, atoms), &target_m_,
                    &block_grad_);
    dl_dlogits_.col(j).segment(row, atoms) = block_grad_ * inv_batch;
  }
  return loss / batch;
}

QTrainStats BootstrappedQLearner::Train(int steps, math::Rng& rng) {
  QTrainStats stats;
  if (replay_.Size() == 0) return stats;
  double loss_sum = 0.0;
  for (int step = 0; step < steps; ++step) {
    for (int j = 0; j < config_.batch_size; ++j) {
      const int slot = replay_.SampleSlot(rng);
      slots_[static_cast<std::size_t>(j)] = slot;
      x_.col(j) = replay_.Obs(slot);
      next_x_.col(j) = replay_.NextObs(slot);
      discounts_[j] =
          BootstrapDiscount(config_.discount, replay_.Steps(slot), replay_.Terminal(slot));
    }
    target_.Forward(next_x_, &target_forward_);
    online_.Forward(x_, &online_forward_);
    double loss = HeadLosses();
    if (online_.HasDistributionalHead()) loss += DistributionalLoss();
    online_.Backward(x_, dl_dq_, dl_dlogits_, &online_forward_, &grads_);
    double norm2 = 0.0;
    for (const Eigen::VectorXf& g : grads_) norm2 += static_cast<double>(g.squaredNorm());
    const double norm = std::sqrt(norm2);
    if (!std::isfinite(norm)) {
      ++stats.nonfinite_steps;  // a non-finite step would poison the network: skip it
      continue;
    }
    if (norm > config_.max_grad_norm) {
      const auto shrink = static_cast<float>(config_.max_grad_norm / norm);
      for (Eigen::VectorXf& g : grads_) g *= shrink;
    }
    const double lr = math::LearningRate(config_.lr, train_steps_);
    for (int i = 0; i < online_.NumParts(); ++i) {
      adam_[static_cast<std::size_t>(i)].Step(lr, grads_[static_cast<std::size_t>(i)],
                                              online_.MutablePart(i).MutableParams());
    }
    ++train_steps_;
    ++stats.steps;
    loss_sum += loss;
  }
  stats.mean_loss = stats.steps > 0 ? loss_sum / stats.steps : 0.0;
  return stats;
}

void BootstrappedQLearner::SyncTarget() {
  for (int i = 0; i < online_.NumParts(); ++i) {
    target_.MutablePart(i).MutableParams() = online_.Part(i).Params();
  }
}

}  // namespace swarm::core::learning
