#include "core/learning/epsilon_greedy.hpp"

#include <random>
#include <stdexcept>

namespace swarm::core::learning {

void Validate(const EpsilonGreedy& rule) {
  if (!(rule.epsilon >= 0.0 && rule.epsilon <= 1.0)) {
    throw std::invalid_argument("EpsilonGreedy: epsilon must be in [0, 1]");
  }
}

int EpsilonGreedyChoose(const EpsilonGreedy& rule, const Eigen::Ref<const Eigen::VectorXd>& values,
                        math::Rng& rng) {
  const Eigen::Index n = values.size();
  if (n < 1) throw std::invalid_argument("EpsilonGreedyChoose: no actions");
  if (rule.epsilon > 0.0) {
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    if (coin(rng) < rule.epsilon) {
      std::uniform_int_distribution<int> pick(0, static_cast<int>(n) - 1);
      return pick(rng);
    }
  }
  Eigen::Index best = 0;
  values.maxCoeff(&best);
  return static_cast<int>(best);
}

int SelectEpsilonGreedy(const EpsilonGreedy& rule, std::span<const math::BayesLinReg> arms,
                        const Eigen::Ref<const Eigen::VectorXd>& phi, math::Rng& rng,
                        DecisionWorkspace* ws) {
  const auto n = static_cast<Eigen::Index>(arms.size());
  if (n < 1) throw std::invalid_argument("SelectEpsilonGreedy: no arms");
  ws->mean.resize(n);
  for (Eigen::Index a = 0; a < n; ++a) {
    ws->mean[a] = arms[static_cast<std::size_t>(a)].PredictMean(phi);
  }
  return EpsilonGreedyChoose(rule, ws->mean, rng);
}

}  // namespace swarm::core::learning
