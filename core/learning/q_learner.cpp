#include "core/learning/q_learner.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/learning/value_targets.hpp"
#include "core/math/grad_clip.hpp"

namespace swarm::core::learning {
namespace {

const QLearnerConfig& Validated(const QLearnerConfig& c) {
  Validate(c);
  return c;
}

// Columns per forward pass of a refit: bounds the buffers whatever refit_samples is.
constexpr int kRefitChunk = 1024;

// Runs task(worker, t) for t in [0, tasks) on `workers` threads (the caller's is worker 0), each
// thread taking the next task until none is left; rethrows the first failure after all joined.
template <typename Task>
void RunTasks(int workers, int tasks, const Task& task) {
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> failures(static_cast<std::size_t>(workers));
  auto work = [&](int worker) {
    try {
      for (int t = next++; t < tasks; t = next++) task(worker, t);
    } catch (...) {
      failures[static_cast<std::size_t>(worker)] = std::current_exception();
      next = tasks;  // the others stop after their current task
    }
  };
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) threads.emplace_back(work, w);
  work(0);
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
}

}  // namespace

void Validate(const QLearnerConfig& c) {
  Validate(c.network);
  if (!(c.discount >= 0.0 && c.discount <= 1.0)) {
    throw std::invalid_argument("QLearnerConfig: discount must be in [0, 1]");
  }
  if (c.batch_size < 1 || c.replay_capacity < 1 || c.refit_samples < 1 || c.refit_threads < 1) {
    throw std::invalid_argument(
        "QLearnerConfig: batch_size, replay_capacity, refit_samples and refit_threads must be "
        ">= 1");
  }
  if (!std::isfinite(c.max_grad_norm) || c.max_grad_norm <= 0.0) {
    throw std::invalid_argument("QLearnerConfig: max_grad_norm must be finite and > 0");
  }
  math::Validate(c.lr);
  math::BayesLinReg probe(c.prior);  // throws on a bad prior
}

QLearner::QLearner(int obs_dim, int num_actions, const QLearnerConfig& config,
                   math::Rng& init_rng)
    : config_(Validated(config)),
      online_(obs_dim, num_actions, config.network, init_rng),
      target_(online_),
      adam_(config.adam, online_.Net().NumParams()),
      replay_(obs_dim, config.replay_capacity) {
  config_.prior.dim = online_.FeatureDim();
  latest_.num_actions = num_actions;
  latest_.support = config.network.support;
  latest_.discount = config.discount;
  latest_.prior = config_.prior;
  latest_.network = target_.Net().Export();
  if (config_.bayesian) {
    const math::BayesLinReg prior(config_.prior);
    latest_.posteriors.assign(static_cast<std::size_t>(num_actions), prior.State());
  }
  x_.resize(obs_dim, config.batch_size);
  next_x_.resize(obs_dim, config.batch_size);
  dl_dy_.resize(DistributionalQNetwork::OutputSize(num_actions, config.network.support.atoms),
                config.batch_size);
}

void QLearner::Add(const Transition& t) {
  if (t.action >= NumActions()) {
    throw std::invalid_argument("QLearner::Add: action " + std::to_string(t.action) +
                                " out of range (|A| = " + std::to_string(NumActions()) + ")");
  }
  replay_.Add(t);
}

QTrainStats QLearner::Train(int steps, math::Rng& rng) {
  QTrainStats stats;
  if (replay_.Size() == 0) return stats;
  const int batch = config_.batch_size;
  const int atoms = config_.network.support.atoms;
  const math::CategoricalSupport& support = config_.network.support;
  std::vector<int> slots(static_cast<std::size_t>(batch));
  double loss_sum = 0.0;
  for (int step = 0; step < steps; ++step) {
    for (int j = 0; j < batch; ++j) {
      const int slot = replay_.SampleSlot(rng);
      slots[static_cast<std::size_t>(j)] = slot;
      x_.col(j) = replay_.Obs(slot);
      next_x_.col(j) = replay_.NextObs(slot);
    }
    // Eq. 5-6 (value_targets.hpp): the target r + gamma^n Z_theta^-(x', a'), a' greedy under
    // theta^-, against the taken action's distribution; the gradient reaches only its logits.
    target_.Forward(next_x_, &target_forward_);
    online_.Net().Forward(x_, &online_ws_);
    dl_dy_.setZero();
    double loss = 0.0;
    const float inv_batch = 1.0f / static_cast<float>(batch);
    for (int j = 0; j < batch; ++j) {
      const int slot = slots[static_cast<std::size_t>(j)];
      const int a_next = GreedyAction(target_forward_, j);
      const Eigen::Index row = static_cast<Eigen::Index>(replay_.Action(slot)) * atoms;
      const double discount =
          BootstrapDiscount(config_.discount, replay_.Steps(slot), replay_.Terminal(slot));
      loss += C51Loss(support, replay_.Reward(slot), discount,
                      DistributionalQNetwork::Probs(target_forward_, atoms, a_next, j),
                      online_ws_.Output().col(j).segment(row, atoms), &target_m_, &block_grad_);
      dl_dy_.col(j).segment(row, atoms) = block_grad_ * inv_batch;
    }
    online_.Net().Backward(x_, dl_dy_, &online_ws_, &grad_);
    const double norm = math::ClipByGlobalNorm<float>(grad_, config_.max_grad_norm);
    if (!std::isfinite(norm)) {
      ++stats.nonfinite_steps;  // a non-finite step would poison the network: skip it
      continue;
    }
    adam_.Step(math::LearningRate(config_.lr, train_steps_), grad_,
               online_.MutableNet().MutableParams());
    ++train_steps_;
    ++stats.steps;
    loss_sum += loss / batch;
  }
  stats.mean_loss = stats.steps > 0 ? loss_sum / stats.steps : 0.0;
  return stats;
}

const QPolicySnapshot& QLearner::Publish() {
  target_.MutableNet().MutableParams() = online_.Net().Params();
  return PublishTarget();
}

const QPolicySnapshot& QLearner::PublishNetwork(const math::MlpParams& network) {
  target_.MutableNet().Import(network);
  return PublishTarget();
}

const QPolicySnapshot& QLearner::PublishTarget() {
  if (config_.bayesian) RefitPosteriors();
  ++latest_.version;
  latest_.transitions = replay_.TotalAdded();
  latest_.network = target_.Net().Export();
  return latest_;
}

void QLearner::RefitPosteriors() {
  const int n = std::min(config_.refit_samples, replay_.Size());
  const int actions = NumActions();
  // Slots by action, oldest first, so each action's regression sees its data in time order.
  std::vector<std::vector<int>> by_action(static_cast<std::size_t>(actions));
  for (int age = n - 1; age >= 0; --age) {
    const int slot = replay_.SlotOfAge(age);
    by_action[static_cast<std::size_t>(replay_.Action(slot))].push_back(slot);
  }
  // Two passes over worker threads, each task written by one thread into its own columns, so
  // the result is the one thread's: the features and targets chunk by chunk (every chunk the
  // same work), then one regression per action.
  std::vector<RefitData> data(static_cast<std::size_t>(actions));
  std::vector<std::pair<int, Eigen::Index>> chunks;  // (action, first column)
  for (int a = 0; a < actions; ++a) {
    const auto count = static_cast<Eigen::Index>(by_action[static_cast<std::size_t>(a)].size());
    data[static_cast<std::size_t>(a)].phi.resize(target_.FeatureDim(), count);
    data[static_cast<std::size_t>(a)].y.resize(count);
    for (Eigen::Index start = 0; start < count; start += kRefitChunk) chunks.emplace_back(a, start);
  }
  const int workers = std::max(1, std::min<int>(config_.refit_threads,
                                                static_cast<int>(chunks.size())));
  std::vector<QForward> forwards(static_cast<std::size_t>(workers - 1));
  RunTasks(workers, static_cast<int>(chunks.size()), [&](int worker, int task) {
    QForward* forward =
        worker == 0 ? &target_forward_ : &forwards[static_cast<std::size_t>(worker - 1)];
    const auto [a, start] = chunks[static_cast<std::size_t>(task)];
    RefitChunk(by_action[static_cast<std::size_t>(a)], start, forward,
               &data[static_cast<std::size_t>(a)]);
  });
  RunTasks(std::min(workers, actions), actions, [&](int, int a) {
    const RefitData& d = data[static_cast<std::size_t>(a)];
    math::BayesLinReg posterior(config_.prior);
    posterior.Refit(d.phi.cast<double>(), d.y);
    latest_.posteriors[static_cast<std::size_t>(a)] = posterior.State();
  });
}

void QLearner::RefitChunk(const std::vector<int>& slots, Eigen::Index start, QForward* forward,
                          RefitData* out) const {
  const Eigen::Index len =
      std::min<Eigen::Index>(kRefitChunk, static_cast<Eigen::Index>(slots.size()) - start);
  Eigen::MatrixXf x(ObsDim(), len);
  Eigen::MatrixXf next_x(ObsDim(), len);
  for (Eigen::Index c = 0; c < len; ++c) {
    const int slot = slots[static_cast<std::size_t>(start + c)];
    x.col(c) = replay_.Obs(slot);
    next_x.col(c) = replay_.NextObs(slot);
  }
  target_.Forward(next_x, forward);
  for (Eigen::Index c = 0; c < len; ++c) {
    const int slot = slots[static_cast<std::size_t>(start + c)];
    out->y[start + c] = MeanBellmanTarget(
        replay_.Reward(slot),
        BootstrapDiscount(config_.discount, replay_.Steps(slot), replay_.Terminal(slot)),
        forward->means.col(c));
  }
  // phi(x) alone: the output layer and its softmax are not needed here.
  target_.Net().ForwardFeatures(x, &forward->mlp);
  out->phi.middleCols(start, len) = forward->Features();
}

QLearnerState QLearner::State() const {
  QLearnerState s;
  s.online = online_.Net().Export();
  s.target = target_.Net().Export();
  s.adam = adam_.Export();
  s.train_steps = train_steps_;
  s.replay = replay_.State();
  s.latest = latest_;
  return s;
}

void QLearner::Restore(const QLearnerState& s) {
  // Build everything first, so a bad state leaves the learner unchanged.
  math::Mlp<float> online(s.online);
  math::Mlp<float> target(s.target);
  if (online.LayerSizes() != online_.Net().LayerSizes() ||
      target.LayerSizes() != online_.Net().LayerSizes()) {
    throw std::invalid_argument("QLearner::Restore: network sizes differ from this learner's");
  }
  Validate(s.latest);
  if (s.latest.network.layer_sizes != online_.Net().LayerSizes() ||
      s.latest.Bayesian() != config_.bayesian) {
    throw std::invalid_argument("QLearner::Restore: snapshot does not fit this learner");
  }
  math::Adam<float> adam(config_.adam, online_.Net().NumParams());
  adam.Restore(s.adam);
  ReplayBuffer replay(ObsDim(), config_.replay_capacity);
  replay.Restore(s.replay);
  if (s.train_steps < 0) throw std::invalid_argument("QLearner::Restore: negative train steps");
  online_.MutableNet().Import(s.online);
  target_.MutableNet().Import(s.target);
  adam_ = std::move(adam);
  replay_ = std::move(replay);
  train_steps_ = s.train_steps;
  latest_ = s.latest;
}

}  // namespace swarm::core::learning
