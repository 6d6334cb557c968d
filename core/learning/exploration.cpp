#include "core/learning/exploration.hpp"

namespace swarm::core::learning {

void Validate(const Exploration& rule) {
  if (const auto* ids = std::get_if<InformationDirected>(&rule)) Validate(*ids);
  if (const auto* eps = std::get_if<EpsilonGreedy>(&rule)) Validate(*eps);
}

int SelectAction(const Exploration& rule, std::span<const math::BayesLinReg> arms,
                 const Eigen::Ref<const Eigen::VectorXd>& phi, math::Rng& rng,
                 DecisionWorkspace* ws) {
  if (const auto* ids = std::get_if<InformationDirected>(&rule)) {
    return SelectIds(*ids, arms, phi, ws);
  }
  if (const auto* ts = std::get_if<Thompson>(&rule)) {
    return SelectThompson(*ts, arms, phi, rng, ws);
  }
  return SelectEpsilonGreedy(std::get<EpsilonGreedy>(rule), arms, phi, rng, ws);
}

}  // namespace swarm::core::learning
