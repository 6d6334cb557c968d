#include "core/learning/bnn_agent.hpp"

#include <stdexcept>

namespace swarm::core::learning {

BnnAgent::BnnAgent(int context_dim, int num_actions, const NetworkTrainingConfig& network,
                   int nn_update_interval, const BayesByBackpropConfig& config, math::Rng& init_rng,
                   int reserve)
    : net_(context_dim, num_actions, network, config, init_rng),
      draw_(net_.MeanNet().LayerSizes()),
      history_(context_dim, num_actions, reserve),
      nn_update_interval_(nn_update_interval) {
  if (nn_update_interval < 1) throw std::invalid_argument("BnnAgent: nn_update_interval < 1");
}

int BnnAgent::Act(const Eigen::Ref<const Eigen::VectorXf>& x, math::Rng& rng) {
  net_.SampleInto(rng, &draw_);
  draw_.Forward(x, &ws_);
  Eigen::Index best = 0;
  ws_.Output().col(0).maxCoeff(&best);
  return static_cast<int>(best);
}

void BnnAgent::Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
                       math::Rng& rng) {
  history_.Append(x, action, reward);
  if (history_.Size() % nn_update_interval_ == 0) {
    nonfinite_steps_ += net_.Train(history_, rng).nonfinite_steps;
  }
}

AgentDiagnostics BnnAgent::Diagnostics() const {
  AgentDiagnostics d{0, net_.MeanNet().FeatureDim(), nonfinite_steps_};
  if (history_.Size() > 0) {
    math::MlpWorkspace<float> ws;
    net_.MeanNet().Forward(history_.Contexts(), &ws);
    d.dead_units = math::CountDeadUnits<float>(ws.Features());
  }
  return d;
}

}  // namespace swarm::core::learning
