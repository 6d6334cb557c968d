#include "core/learning/bandit_history.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::core::learning {

BanditHistory::BanditHistory(int context_dim, int num_actions, int reserve)
    : num_actions_(num_actions) {
  if (context_dim < 1 || num_actions < 1 || reserve < 0) {
    throw std::invalid_argument(
        "BanditHistory: context_dim and num_actions must be >= 1, reserve >= 0");
  }
  contexts_.resize(context_dim, reserve);
  actions_.reserve(static_cast<std::size_t>(reserve));
  rewards_.reserve(static_cast<std::size_t>(reserve));
}

void BanditHistory::Append(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward) {
  if (x.size() != contexts_.rows()) {
    throw std::invalid_argument("BanditHistory::Append: context has the wrong size");
  }
  if (action < 0 || action >= num_actions_) {
    throw std::invalid_argument("BanditHistory::Append: action out of range");
  }
  if (!std::isfinite(reward))
    throw std::invalid_argument("BanditHistory::Append: reward not finite");
  if (size_ == contexts_.cols()) {
    // Geometric growth keeps Append amortised O(context_dim).
    contexts_.conservativeResize(Eigen::NoChange, std::max<Eigen::Index>(64, 2 * contexts_.cols()));
  }
  contexts_.col(size_) = x;
  if (sparse_binary_) AppendActive(x);
  actions_.push_back(action);
  rewards_.push_back(reward);
  ++size_;
}

void BanditHistory::AppendActive(const Eigen::Ref<const Eigen::VectorXf>& x) {
  const Eigen::Index ones = (x.array() == 1.0f).count();
  const bool binary = ones + (x.array() == 0.0f).count() == x.size();
  if (!binary || (size_ > 0 && ones != active_.rows())) {
    sparse_binary_ = false;
    active_.resize(0, 0);
    return;
  }
  if (size_ == 0) active_.resize(ones, contexts_.cols());
  if (active_.cols() < contexts_.cols()) {
    active_.conservativeResize(Eigen::NoChange, contexts_.cols());
  }
  Eigen::Index k = 0;
  for (Eigen::Index r = 0; r < x.size(); ++r) {
    if (x(r) == 1.0f) active_(k++, size_) = static_cast<std::int32_t>(r);
  }
}

}  // namespace swarm::core::learning
