#pragma once
/// Everything a bandit agent has observed: contexts, chosen actions and rewards, in order.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace swarm::core::learning {

/// Append-only store of (x_t, a_t, r_t). Contexts are kept as float COLUMNS (the Mlp batch
/// layout), so the first n observations are the block Contexts().leftCols(n).
class BanditHistory {
 public:
  /// context_dim >= 1, num_actions >= 1; `reserve` observations are pre-allocated (>= 0).
  BanditHistory(int context_dim, int num_actions, int reserve = 0);

  /// Appends one observation. x: context_dim values; action in [0, num_actions); reward finite.
  /// Throws std::invalid_argument otherwise. Amortised O(context_dim).
  void Append(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward);

  int Size() const { return size_; }
  int ContextDim() const { return static_cast<int>(contexts_.rows()); }
  int NumActions() const { return num_actions_; }

  /// Contexts of observations [0, Size()) as columns (context_dim x Size()).
  Eigen::Ref<const Eigen::MatrixXf> Contexts() const { return contexts_.leftCols(size_); }
  /// Context of observation i (context_dim x 1).
  Eigen::Ref<const Eigen::VectorXf> Context(int i) const { return contexts_.col(i); }
  int Action(int i) const { return actions_[static_cast<std::size_t>(i)]; }
  double Reward(int i) const { return rewards_[static_cast<std::size_t>(i)]; }

 private:
  Eigen::MatrixXf contexts_;  // context_dim x capacity
  std::vector<int> actions_;
  std::vector<double> rewards_;
  int num_actions_;
  int size_{0};
};

}  // namespace swarm::core::learning
