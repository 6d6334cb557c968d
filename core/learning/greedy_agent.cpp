#include "core/learning/greedy_agent.hpp"

#include <stdexcept>

namespace swarm::core::learning {

GreedyAgent::GreedyAgent(int context_dim, int num_actions, const NetworkTrainingConfig& network,
                         int nn_update_interval, const EpsilonGreedy& rule, math::Rng& init_rng,
                         int reserve)
    : network_(context_dim, num_actions, network, init_rng),
      history_(context_dim, num_actions, reserve),
      nn_update_interval_(nn_update_interval),
      rule_(rule) {
  if (nn_update_interval < 1) throw std::invalid_argument("GreedyAgent: nn_update_interval < 1");
  Validate(rule);
}

int GreedyAgent::Act(const Eigen::Ref<const Eigen::VectorXf>& x, math::Rng& rng) {
  network_.Forward(x, &ws_);
  values_ = ws_.Output().col(0).cast<double>();
  return EpsilonGreedyChoose(rule_, values_, rng);
}

void GreedyAgent::Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
                          math::Rng& rng) {
  history_.Append(x, action, reward);
  if (history_.Size() % nn_update_interval_ == 0) {
    nonfinite_steps_ += network_.Train(history_, {}, rng).nonfinite_steps;
  }
}

AgentDiagnostics GreedyAgent::Diagnostics() const {
  return {DeadFeatureUnits(network_, history_), network_.FeatureDim(), nonfinite_steps_};
}

}  // namespace swarm::core::learning
