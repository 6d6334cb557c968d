#pragma once
/// The learning half of the bootstrapped MDP baselines (Bootstrapped DQN, Osband et al. 2016;
/// Bootstrapped IDS, Nikolov et al. 2019): a replay buffer whose transitions each carry a
/// bootstrap mask (bootstrap_mask.hpp), an online BootstrappedQNetwork trained on minibatches,
/// and a target network.
///
/// One train step on a minibatch j = 1..B (slots drawn uniformly from the replay):
///   Q-head k:  y_kj = r_j + gamma^n_j (1 - terminal_j) max_a Q^-_k(x'_j, a)   (Osband §3: each
///              head bootstraps from its own target head)
///              L_k = (1/B) sum_j w_kj Huber(Q_k(x_j, a_j) - y_kj),  w_kj the mask weight, so a
///              head's loss and gradient see only the transitions its mask includes;
///   C51 head:  the cross-entropy of q_learner.hpp (Eq. 5-6, a' greedy under the target C51
///              means), L_Z = (1/B) sum_j CE_j;
///   total      L = (1/K) sum_k L_k + L_Z. The 1/K is Osband's normalisation of the torso's
///              gradient, which otherwise grows with the number of heads.
/// The gradient over all parts is clipped by its global norm, then one Adam step per part.
/// SyncTarget() copies the online network into the target (every target_update_interval steps
/// of the agent).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/learning/bootstrap_mask.hpp"
#include "core/learning/bootstrapped_q_network.hpp"
#include "core/learning/q_learner.hpp"
#include "core/learning/replay_buffer.hpp"
#include "core/learning/transition.hpp"
#include "core/math/adam.hpp"
#include "core/math/lr_schedule.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// Defaults: paper §VII-B (lr 1e-3 -> 1e-5, batch 32, through `network` two hidden layers of
/// 64), Osband et al. 2016 (K = 10 heads, Bernoulli masks with p = 0.5), Mnih et al. 2015
/// (Huber loss with delta 1, gamma 0.99).
struct BootstrappedQLearnerConfig {
  BootstrappedQNetworkConfig network{};
  /// K and the mask rule.
  BootstrapConfig bootstrap{10, BootstrapMask::kBernoulli, 0.5};
  double discount{0.99};       ///< gamma in [0, 1]
  int batch_size{32};          ///< >= 1
  int replay_capacity{50000};  ///< >= 1
  math::AdamConfig adam{};
  /// Per train step; the paper decays 1e-3 -> 1e-5 over training (set the horizon to the run).
  math::LrSchedule lr{math::ExponentialDecayLr{1e-3, 1e-5, 50000}};
  double max_grad_norm{10.0};  ///< global-norm clip over all parts, > 0
  double huber_delta{1.0};     ///< > 0; TD errors beyond it get a constant gradient
};

/// Throws std::invalid_argument if a field is out of range.
void Validate(const BootstrappedQLearnerConfig& config);

class BootstrappedQLearner {
 public:
  /// Online and target networks start equal (drawn from init_rng). Throws
  /// std::invalid_argument on bad sizes or config.
  BootstrappedQLearner(int obs_dim, int num_actions, const BootstrappedQLearnerConfig& config,
                       math::Rng& init_rng);

  /// Stores a transition with a fresh mask drawn from mask_rng (K weights).
  void Add(const Transition& t, math::Rng& mask_rng);
  /// Stores a transition with the given mask (K x 1, finite, >= 0). ReplayBuffer::Add checks
  /// the transition; the action must be < |A| and the mask of size K (std::invalid_argument).
  void Add(const Transition& t, const Eigen::Ref<const Eigen::VectorXf>& mask);

  /// `steps` minibatch steps (does nothing without data). rng draws the minibatches.
  QTrainStats Train(int steps, math::Rng& rng);

  /// theta^- <- theta.
  void SyncTarget();

  /// Mask weights of a stored slot (K x 1).
  Eigen::Ref<const Eigen::VectorXf> Mask(int slot) const { return masks_.col(slot); }

  const ReplayBuffer& Replay() const { return replay_; }
  const BootstrappedQLearnerConfig& Config() const { return config_; }
  const BootstrappedQNetwork& Online() const { return online_; }
  const BootstrappedQNetwork& Target() const { return target_; }
  std::int64_t TrainSteps() const { return train_steps_; }
  int NumHeads() const { return online_.NumHeads(); }
  int NumActions() const { return online_.NumActions(); }

 private:
  // The TD loss of every Q-head into dl_dq_; returns sum_k L_k / K.
  double HeadLosses();
  // The C51 loss into dl_dlogits_; returns L_Z.
  double DistributionalLoss();

  BootstrappedQLearnerConfig config_;
  BootstrappedQNetwork online_;
  BootstrappedQNetwork target_;
  std::vector<math::Adam<float>> adam_;  ///< one per network part
  ReplayBuffer replay_;
  Eigen::MatrixXf masks_;  ///< K x capacity, column = replay slot
  std::int64_t train_steps_{0};
  // Minibatch buffers, sized once.
  std::vector<int> slots_;
  Eigen::MatrixXf x_;
  Eigen::MatrixXf next_x_;
  Eigen::VectorXd discounts_;    ///< B x 1 bootstrap discounts of the minibatch
  Eigen::VectorXd next_values_;  ///< |A| x 1 values of one x' (a Q-head's, or the C51 means)
  Eigen::MatrixXf dl_dq_;        ///< (K |A|) x B
  Eigen::MatrixXf dl_dlogits_;   ///< (|A| atoms) x B (0 rows without a C51 head)
  Eigen::VectorXf target_m_;
  Eigen::VectorXf block_grad_;
  Eigen::VectorXf mask_;
  std::vector<Eigen::VectorXf> grads_;
  BootstrappedForward online_forward_;
  BootstrappedForward target_forward_;
};

}  // namespace swarm::core::learning
