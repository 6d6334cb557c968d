#pragma once
/// Everything a bandit agent has observed: contexts, chosen actions and rewards, in order.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/math/sparse_binary.hpp"

namespace swarm::core::learning {

/// Append-only store of (x_t, a_t, r_t). Contexts are kept as float COLUMNS (the Mlp batch
/// layout), so the first n observations are the block Contexts().leftCols(n).
///
/// While every context is binary (entries exactly 0 or 1) with the same number of ones (Mushroom:
/// 22 of 117), the history also keeps each context's active indices in the sparse layout of
/// core/math/sparse_binary.hpp, so networks can train on them without touching the zeros. The
/// first context that breaks the pattern switches this off for good.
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

  /// True while all stored contexts are binary with the same number of ones (true when empty).
  bool IsSparseBinary() const { return sparse_binary_; }
  /// Ones per context; meaningful if IsSparseBinary() and Size() > 0.
  int NumActive() const { return static_cast<int>(active_.rows()); }
  /// Active indices of observations [0, Size()) (NumActive() x Size(); column i lists the rows
  /// of Context(i) that are 1, ascending). Empty unless IsSparseBinary().
  Eigen::Ref<const math::ActiveIndices> ActiveInputs() const {
    return active_.leftCols(sparse_binary_ ? size_ : 0);
  }
  double Reward(int i) const { return rewards_[static_cast<std::size_t>(i)]; }

 private:
  // Appends the indices of x's ones to active_, or switches the sparse layout off.
  void AppendActive(const Eigen::Ref<const Eigen::VectorXf>& x);

  Eigen::MatrixXf contexts_;  // context_dim x capacity
  bool sparse_binary_{true};
  math::ActiveIndices active_;  // NumActive() x capacity while sparse_binary_
  std::vector<int> actions_;
  std::vector<double> rewards_;
  int num_actions_;
  int size_{0};
};

}  // namespace swarm::core::learning
