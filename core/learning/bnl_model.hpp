#pragma once
/// Bayesian Neural Linear model (paper §IV-C): a network learns features phi(x) (its last hidden
/// layer) and each action a has its own Normal-Inverse-Gamma linear regression of the reward on
/// phi(x). The two parts learn on different time scales:
///   - every nn_update_interval observations the network is retrained on all stored data and
///     every posterior is refit from scratch on the new features of all stored data;
///   - in between, each observation is absorbed by a rank-one update of its action's posterior,
///     every blr_update_interval observations (queued observations are applied together).

#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/learning/bandit_history.hpp"
#include "core/learning/reward_network.hpp"
#include "core/math/bayes_linreg.hpp"
#include "core/math/mlp.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

/// Defaults: paper §VII-A and Riquelme et al. 2018 (DESIGN.md §7).
struct BnlModelConfig {
  NetworkTrainingConfig network{};
  /// Prior of every action's posterior (dim is overwritten with the feature dimension).
  math::BayesLinRegConfig prior{1, 0.25, 6.0, 6.0};
  /// Retrain the network every K observations (paper: 50; >= 1).
  int nn_update_interval{50};
  /// Apply queued rank-one posterior updates every M observations (paper: 1; >= 1).
  int blr_update_interval{1};
};

/// Throws std::invalid_argument if a field is out of range.
void Validate(const BnlModelConfig& config);

class BnlModel {
 public:
  /// context_dim >= 1, num_actions >= 1; the network is initialised from init_rng.
  BnlModel(int context_dim, int num_actions, const BnlModelConfig& config, math::Rng& init_rng,
           int reserve = 0);

  /// phi(x) (d x 1, double) of one context with the current network. The reference stays valid
  /// until the next call. Allocation-free after the first call.
  const Eigen::VectorXd& Features(const Eigen::Ref<const Eigen::VectorXf>& x);

  /// Records (x, a, r) and runs the schedule in the file comment. If `phi` is given it must be
  /// Features(x) from the current network (saves a forward pass). rng drives the minibatches.
  void Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
               math::Rng& rng, const Eigen::VectorXd* phi = nullptr);

  /// Retrains the network on all data and refits every posterior (what Observe does every
  /// nn_update_interval observations).
  void Retrain(math::Rng& rng);

  /// Refits every posterior from the features of all stored data under the current network.
  void RefitPosteriors();

  /// One posterior per action.
  std::span<const math::BayesLinReg> Posteriors() const { return arms_; }
  const BanditHistory& History() const { return history_; }
  const RewardNetwork& Network() const { return network_; }
  int FeatureDim() const { return network_.FeatureDim(); }
  /// Rank-one updates queued for the next blr_update_interval boundary.
  int PendingUpdates() const { return static_cast<int>(pending_.size()); }
  /// Hidden units of the feature layer that are zero on every stored context (0 if no data).
  int DeadFeatureUnits() const;
  /// Steps skipped because of a non-finite gradient, over all retrains.
  int NonfiniteSteps() const { return nonfinite_steps_; }

 private:
  void FlushPending();

  BnlModelConfig config_;
  RewardNetwork network_;
  std::vector<math::BayesLinReg> arms_;
  BanditHistory history_;
  std::vector<int> pending_;  // history indices awaiting their rank-one update
  int nonfinite_steps_{0};
  // Buffers: single-context forward pass, its features, the full-data pass for refits.
  math::MlpWorkspace<float> single_ws_;
  Eigen::VectorXd phi_;
  math::MlpWorkspace<float> all_ws_;
  Eigen::MatrixXd arm_phi_;
  Eigen::VectorXd arm_y_;
};

}  // namespace swarm::core::learning
