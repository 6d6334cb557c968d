#include "core/learning/reward_network.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/math/grad_clip.hpp"
#include "core/math/loss.hpp"

namespace swarm::core::learning {
namespace {

// Validates the config first, so the network is never built from a bad one.
std::vector<int> LayerSizes(int input_dim, int num_actions, const NetworkTrainingConfig& c) {
  Validate(c);
  return math::MlpLayerSizes(input_dim, c.hidden_sizes, num_actions);
}

std::variant<math::Adam<float>, math::RmsProp<float>> MakeOptimizer(const NetworkTrainingConfig& c,
                                                                    Eigen::Index num_params) {
  if (c.optimizer == OptimizerKind::kAdam) return math::Adam<float>(c.adam, num_params);
  return math::RmsProp<float>(c.rmsprop, num_params);
}

}  // namespace

void Validate(const NetworkTrainingConfig& config) {
  if (config.hidden_sizes.empty()) {
    throw std::invalid_argument("NetworkTrainingConfig: need at least one hidden layer");
  }
  for (int h : config.hidden_sizes) {
    if (h < 1) throw std::invalid_argument("NetworkTrainingConfig: hidden sizes must be >= 1");
  }
  if (config.batch_size < 1 || config.steps_per_retrain < 0) {
    throw std::invalid_argument(
        "NetworkTrainingConfig: batch_size must be >= 1 and steps_per_retrain >= 0");
  }
  if (!std::isfinite(config.max_grad_norm) || config.max_grad_norm <= 0.0) {
    throw std::invalid_argument("NetworkTrainingConfig: max_grad_norm must be finite and > 0");
  }
  if (!std::isfinite(config.weight_decay) || config.weight_decay < 0.0) {
    throw std::invalid_argument("NetworkTrainingConfig: weight_decay must be finite and >= 0");
  }
  math::Validate(config.lr);
}

RewardNetwork::RewardNetwork(int input_dim, int num_actions, const NetworkTrainingConfig& config,
                             math::Rng& init_rng)
    : config_(config),
      net_(LayerSizes(input_dim, num_actions, config), config.init, init_rng),
      optimizer_(MakeOptimizer(config, net_.NumParams())) {
  x_.resize(input_dim, config.batch_size);
  target_.resize(num_actions, config.batch_size);
  mask_.resize(num_actions, config.batch_size);
}

TrainStats RewardNetwork::Train(const BanditHistory& history, std::span<const int> pool,
                                math::Rng& rng) {
  TrainStats stats;
  const int n = pool.empty() ? history.Size() : static_cast<int>(pool.size());
  if (n == 0) return stats;
  if (history.ContextDim() != net_.InputDim() || history.NumActions() != net_.OutputDim()) {
    throw std::invalid_argument("RewardNetwork::Train: history does not match the network");
  }
  const bool sparse = UseSparseInputPath(history);
  const Eigen::Ref<const math::ActiveIndices> stored_active = history.ActiveInputs();
  if (sparse && (active_.rows() != stored_active.rows() || active_.cols() != config_.batch_size)) {
    active_.resize(stored_active.rows(), config_.batch_size);
  }
  std::uniform_int_distribution<int> pick(0, n - 1);
  if (config_.restart_schedule) schedule_step_ = 0;
  for (int step = 0; step < config_.steps_per_retrain; ++step) {
    // Gather the minibatch: contexts (dense columns or active indices), and the reward only on
    // the action taken.
    mask_.setZero();
    target_.setZero();
    for (int j = 0; j < config_.batch_size; ++j) {
      const int k = pick(rng);
      const int i = pool.empty() ? k : pool[static_cast<std::size_t>(k)];
      if (sparse) {
        active_.col(j) = stored_active.col(i);
      } else {
        x_.col(j) = history.Context(i);
      }
      const int a = history.Action(i);
      target_(a, j) = static_cast<float>(history.Reward(i));
      mask_(a, j) = 1.0f;
    }
    if (sparse) {
      net_.ForwardSparseBinary(active_, &ws_);
    } else {
      net_.Forward(x_, &ws_);
    }
    stats.last_loss = math::MaskedMeanSquaredError<float>(ws_.Output(), target_, mask_, &dl_dy_);
    if (sparse) {
      net_.BackwardSparseBinary(active_, dl_dy_, &ws_, &grad_);
    } else {
      net_.Backward(x_, dl_dy_, &ws_, &grad_);
    }
    const double norm = math::ClipByGlobalNorm<float>(grad_, config_.max_grad_norm);
    if (!std::isfinite(norm)) {
      ++stats.nonfinite_steps;  // skip the step: a non-finite update would poison the network
      continue;
    }
    OptimizerStep(math::LearningRate(config_.lr, schedule_step_++));
  }
  return stats;
}

void RewardNetwork::OptimizerStep(double lr) {
  std::visit([&](auto& opt) { opt.Step(lr, grad_, net_.MutableParams()); }, optimizer_);
  if (config_.weight_decay > 0.0) {
    net_.MutableParams() *= static_cast<float>(1.0 - lr * config_.weight_decay);
  }
}

void RewardNetwork::ForwardHistory(const BanditHistory& history,
                                   math::MlpWorkspace<float>* ws) const {
  if (UseSparseInputPath(history)) {
    net_.ForwardSparseBinary(history.ActiveInputs(), ws);
  } else {
    net_.Forward(history.Contexts(), ws);
  }
}

bool UseSparseInputPath(const BanditHistory& history) {
  return history.Size() > 0 && history.IsSparseBinary() &&
         4 * history.NumActive() <= history.ContextDim();
}

int DeadFeatureUnits(const RewardNetwork& network, const BanditHistory& history) {
  if (history.Size() == 0) return 0;
  math::MlpWorkspace<float> ws;
  network.ForwardHistory(history, &ws);
  return math::CountDeadUnits<float>(ws.Features());
}

}  // namespace swarm::core::learning
