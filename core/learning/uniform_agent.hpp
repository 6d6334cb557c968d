#pragma once
/// The uniform baseline: every action with probability 1/|A|, learning nothing.

#include <Eigen/Core>
#include <random>
#include <stdexcept>

#include "core/learning/agent_diagnostics.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

class UniformAgent {
 public:
  /// num_actions >= 1 (std::invalid_argument otherwise).
  explicit UniformAgent(int num_actions) : num_actions_(num_actions) {
    if (num_actions < 1) throw std::invalid_argument("UniformAgent: num_actions < 1");
  }
  int Act(const Eigen::Ref<const Eigen::VectorXf>& /*x*/, math::Rng& rng) const {
    std::uniform_int_distribution<int> pick(0, num_actions_ - 1);
    return pick(rng);
  }
  void Observe(const Eigen::Ref<const Eigen::VectorXf>& /*x*/, int /*action*/, double /*reward*/,
               math::Rng& /*rng*/) const {}
  AgentDiagnostics Diagnostics() const { return {}; }

 private:
  int num_actions_;
};

}  // namespace swarm::core::learning
