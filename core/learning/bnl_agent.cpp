#include "core/learning/bnl_agent.hpp"

namespace swarm::core::learning {
namespace {

const Exploration& Validated(const Exploration& rule) {
  Validate(rule);
  return rule;
}

}  // namespace

BnlAgent::BnlAgent(int context_dim, int num_actions, const BnlModelConfig& model,
                   const Exploration& rule, math::Rng& init_rng, int reserve)
    : model_(context_dim, num_actions, model, init_rng, reserve), rule_(Validated(rule)) {}

int BnlAgent::Act(const Eigen::Ref<const Eigen::VectorXf>& x, math::Rng& rng) {
  last_phi_ = model_.Features(x);
  last_x_ = x;
  return SelectAction(rule_, model_.Posteriors(), last_phi_, rng, &ws_);
}

void BnlAgent::Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
                       math::Rng& rng) {
  // The network only changes inside Observe, so the features computed in Act are still current.
  const bool same = last_x_.size() == x.size() && last_x_ == x;
  model_.Observe(x, action, reward, rng, same ? &last_phi_ : nullptr);
  last_x_.resize(0);
}

AgentDiagnostics BnlAgent::Diagnostics() const {
  return {model_.DeadFeatureUnits(), model_.FeatureDim(), model_.NonfiniteSteps()};
}

}  // namespace swarm::core::learning
