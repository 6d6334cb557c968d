#pragma once
/// The learning half of the BNL MDP agent (paper §V-B, Fig. 1; §VI-D): a replay buffer, an
/// online C51 network trained on minibatches, a target network, and the per-action Bayesian
/// linear regressions on the target network's last hidden layer. It is the same code in the
/// single-process agent (MdpAgent, `bnl-bench mdp`) and in the swarm's central learner process.
///
/// Two clocks:
///   - Train(steps): minibatch steps of the C51 cross-entropy on the projected Bellman target
///     (Bellemare et al. 2017), with the target network theta^- for the next-state distribution
///     and its greedy action a' = argmax_a E[Z_theta^-(x', a)] (paper Eq. 5-6; C51Loss in
///     value_targets.hpp).
///   - Publish(): theta^- <- theta, then every action's posterior is refit from scratch on
///     (phi_theta^-(x_j), y_j) for the `refit_samples` most recent transitions j with that
///     action, y_j = r_j + gamma^n_j (1 - terminal_j) max_a E[Z_theta^-(x'_j, a)] (the mean of
///     the C51 target, paper §V-B, MeanBellmanTarget; n_j = 1 unless the transition is an n-step
///     one). The result is a new QPolicySnapshot version. The actors' rank-one updates use the
///     same target (q_actor.hpp).
///
/// Variants are configuration: `bayesian = false` gives the network alone (DQN with a C51 head,
/// the reference learner); the exploration rule lives in the actor (q_actor.hpp).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/learning/distributional_q_network.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "core/learning/replay_buffer.hpp"
#include "core/learning/transition.hpp"
#include "core/math/adam.hpp"
#include "core/math/bayes_linreg.hpp"
#include "core/math/lr_schedule.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// Defaults: paper §VII-B (two hidden layers of 64, lr 1e-3 -> 1e-5, batch 32), Bellemare et al.
/// 2017 (51 atoms, gamma 0.99), Riquelme et al. 2018 (a0 = b0 = 6). The support bounds, replay
/// size, lr horizon and prior precision are per task.
struct QLearnerConfig {
  QNetworkConfig network{};
  double discount{0.99};      ///< gamma in [0, 1]
  int batch_size{32};         ///< >= 1
  int replay_capacity{50000};  ///< >= 1
  math::AdamConfig adam{};
  /// Per train step; the paper decays 1e-3 -> 1e-5 over training (set the horizon to the run).
  math::LrSchedule lr{math::ExponentialDecayLr{1e-3, 1e-5, 50000}};
  double max_grad_norm{10.0};  ///< global-norm clip, > 0
  /// Per-action posteriors on phi(x) (BNL); false = the network alone (DQN).
  bool bayesian{true};
  /// Prior of every posterior (dim is set to the feature dimension).
  math::BayesLinRegConfig prior{1, 1.0, 6.0, 6.0};
  /// Most recent transitions every refit uses (>= 1).
  int refit_samples{10000};
  /// Threads a refit spreads its work over (>= 1): chunks of features and targets, then one
  /// regression per action, each computed by one thread exactly as with a single thread, so the
  /// snapshot does not depend on it (bench/micro/mdp_bench.cpp, BM_MdpPublish).
  int refit_threads{1};
};

/// Throws std::invalid_argument if a field is out of range.
void Validate(const QLearnerConfig& config);

struct QTrainStats {
  int steps{0};            ///< optimiser steps taken
  int nonfinite_steps{0};  ///< skipped because the gradient was not finite
  double mean_loss{0.0};   ///< mean cross-entropy over the steps taken
};

/// Everything a checkpoint needs to continue training exactly.
struct QLearnerState {
  math::MlpParams online;
  math::MlpParams target;
  math::Adam<float>::State adam;
  std::int64_t train_steps{0};
  ReplayBufferState replay;
  QPolicySnapshot latest;  ///< the last published snapshot
};

class QLearner {
 public:
  /// Online and target networks start equal (drawn from init_rng); Latest() is version 0 with
  /// prior posteriors. Throws std::invalid_argument on bad sizes or config.
  QLearner(int obs_dim, int num_actions, const QLearnerConfig& config, math::Rng& init_rng);

  /// Stores a transition in the replay buffer (ReplayBuffer::Add checks it; the action must
  /// also be < |A|).
  void Add(const Transition& t);

  /// `steps` minibatch steps (does nothing without data). rng draws the minibatches.
  QTrainStats Train(int steps, math::Rng& rng);

  /// theta^- <- theta, posterior refit, version + 1 (file comment). Returns the new snapshot.
  const QPolicySnapshot& Publish();

  /// Publishes `network` in place of theta: theta^- <- network, posterior refit on its features,
  /// version + 1, as Publish() does with theta. The online network, the optimiser and the replay
  /// buffer are unchanged. For a weight average of earlier snapshots (core/math/param_average.hpp;
  /// learner/checkpoint_average.hpp). Throws std::invalid_argument if network's shape differs.
  const QPolicySnapshot& PublishNetwork(const math::MlpParams& network);

  /// The last published snapshot.
  const QPolicySnapshot& Latest() const { return latest_; }

  const ReplayBuffer& Replay() const { return replay_; }
  const QLearnerConfig& Config() const { return config_; }
  const DistributionalQNetwork& Online() const { return online_; }
  std::int64_t TrainSteps() const { return train_steps_; }
  int ObsDim() const { return online_.ObsDim(); }
  int NumActions() const { return online_.NumActions(); }

  /// Checkpoint export/import. Restore throws std::invalid_argument if the state does not fit
  /// this learner's sizes; on failure the learner is unchanged.
  QLearnerState State() const;
  void Restore(const QLearnerState& state);

 private:
  // The tail of Publish and PublishNetwork once theta^- is set: refit, version + 1, snapshot.
  const QPolicySnapshot& PublishTarget();
  void RefitPosteriors();
  // One action's regression data: phi(x_j) (d x count) and y_j, in the order of its slots.
  struct RefitData {
    Eigen::MatrixXf phi;
    Eigen::VectorXd y;
  };
  // Columns [start, start + chunk) of *out from the action's replay slots (oldest first).
  void RefitChunk(const std::vector<int>& slots, Eigen::Index start, QForward* forward,
                  RefitData* out) const;

  QLearnerConfig config_;
  DistributionalQNetwork online_;
  DistributionalQNetwork target_;
  math::Adam<float> adam_;
  ReplayBuffer replay_;
  std::int64_t train_steps_{0};
  QPolicySnapshot latest_;
  // Minibatch buffers, sized once.
  Eigen::MatrixXf x_;
  Eigen::MatrixXf next_x_;
  Eigen::VectorXf target_m_;  ///< K x 1 projected target of one sample
  Eigen::MatrixXf dl_dy_;
  Eigen::VectorXf grad_;
  Eigen::VectorXf block_grad_;
  math::MlpWorkspace<float> online_ws_;
  QForward target_forward_;
};

}  // namespace swarm::core::learning
