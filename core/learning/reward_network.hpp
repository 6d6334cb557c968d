#pragma once
/// A ReLU network that regresses each action's reward on the context (one output per action),
/// trained on a BanditHistory with masked squared error: the shared trainer of the BNL model,
/// the bootstrapped ensemble and the greedy baseline. Its hyperparameters are the single
/// training configuration of the Mushroom experiment (issue 2: one set for all methods).

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "core/learning/bandit_history.hpp"
#include "core/math/adam.hpp"
#include "core/math/lr_schedule.hpp"
#include "core/math/mlp.hpp"
#include "core/math/rmsprop.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// The optimiser family used for every network.
enum class OptimizerKind { kAdam, kRmsProp };

/// Network shape and training hyperparameters. Shape and schedule follow the paper (§VII-A,
/// DESIGN.md §7); optimiser, initialisation, learning rate and clipping were chosen on tuning
/// seeds (docs/results/bandit.md) and are shared by all methods.
struct NetworkTrainingConfig {
  /// Hidden layer widths (paper: one layer of 50). The last one is the BNL feature dimension d.
  std::vector<int> hidden_sizes{50};
  /// Minibatch size B (paper: 512), drawn uniformly with replacement from the stored data.
  int batch_size{512};
  /// Minibatch steps per retrain (Riquelme et al.: 100).
  int steps_per_retrain{100};
  /// Weight initialisation (He uniform for ReLU; small positive hidden bias keeps units alive).
  math::MlpInitConfig init{math::WeightInit::kHeUniform, 0.05, 0.0, 1.0};
  OptimizerKind optimizer{OptimizerKind::kAdam};
  math::AdamConfig adam{};
  /// RMSProp with the running mean square starting at 1, as TF 1 (Riquelme et al.) does.
  math::RmsPropConfig rmsprop{0.9, 1e-8, 1.0};
  /// Learning rate per optimiser step, evaluated at the schedule step t (see restart_schedule).
  math::LrSchedule lr{math::ConstantLr{1e-3}};
  /// If true, t restarts at 0 on every retrain (Riquelme et al.'s reset_lr: each retrain starts
  /// at the full rate and decays within it); if false, t counts all steps of the run.
  bool restart_schedule{true};
  /// Global-norm gradient clipping threshold (> 0).
  double max_grad_norm{5.0};
  /// Decoupled weight decay (Loshchilov & Hutter 2019, "AdamW"): after each step every parameter
  /// is multiplied by (1 - lr * weight_decay) (>= 0; 0 = off). The networks are retrained for
  /// thousands of epochs on small, noisy data; without it they memorise the reward noise.
  double weight_decay{1.0};
};

/// Throws std::invalid_argument if a field is out of range.
void Validate(const NetworkTrainingConfig& config);

/// Statistics of one Train call.
struct TrainStats {
  double last_loss{0.0};   ///< masked MSE of the last minibatch (before its step)
  int nonfinite_steps{0};  ///< steps skipped because the gradient was not finite
};

/// Network input_dim -> hidden_sizes -> num_actions with its optimiser state and buffers.
class RewardNetwork {
 public:
  /// Throws std::invalid_argument on bad sizes or config. Parameters are drawn from init_rng.
  RewardNetwork(int input_dim, int num_actions, const NetworkTrainingConfig& config,
                math::Rng& init_rng);

  /// config.steps_per_retrain minibatch steps of masked MSE on the rewards of the actions taken.
  /// Samples are drawn uniformly with replacement from `pool` (indices into `history`; repeats
  /// weight a sample), or from all of history when pool is empty. Does nothing if there is no
  /// data. Allocation-free after the first call. Uses the sparse first layer when
  /// UseSparseInputPath(history).
  TrainStats Train(const BanditHistory& history, std::span<const int> pool, math::Rng& rng);

  /// Forward pass of a batch (input_dim x n, columns are contexts) into ws.
  void Forward(const Eigen::Ref<const Eigen::MatrixXf>& x, math::MlpWorkspace<float>* ws) const {
    net_.Forward(x, ws);
  }

  /// Forward pass of every stored context of `history` (Size() >= 1) into ws, on the sparse
  /// path when UseSparseInputPath(history). Column i of the result is context i.
  void ForwardHistory(const BanditHistory& history, math::MlpWorkspace<float>* ws) const;

  const math::Mlp<float>& Net() const { return net_; }
  int FeatureDim() const { return net_.FeatureDim(); }
  int NumActions() const { return net_.OutputDim(); }

 private:
  void OptimizerStep(double lr);

  NetworkTrainingConfig config_;
  math::Mlp<float> net_;
  std::variant<math::Adam<float>, math::RmsProp<float>> optimizer_;
  std::int64_t schedule_step_{0};
  // Minibatch buffers, sized once.
  math::MlpWorkspace<float> ws_;
  Eigen::MatrixXf x_;
  math::ActiveIndices active_;  // the minibatch's active inputs on the sparse path
  Eigen::MatrixXf target_;
  Eigen::MatrixXf mask_;
  Eigen::MatrixXf dl_dy_;
  Eigen::VectorXf grad_;
};

/// Whether networks train and predict on `history` through the sparse binary first layer
/// (core/math/sparse_binary.hpp): the contexts are binary with a fixed number of ones and at most
/// a quarter of the inputs are active. The dense GEMM wins again near a third to a half active
/// (measured on 117 inputs, 50 hidden units, batch 512); results agree either way to float
/// rounding, only the summation order differs.
bool UseSparseInputPath(const BanditHistory& history);

/// Dead feature units of `network` (units of its last hidden layer that are zero on every
/// context of `history`); 0 without data.
int DeadFeatureUnits(const RewardNetwork& network, const BanditHistory& history);

}  // namespace swarm::core::learning
