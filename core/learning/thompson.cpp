#include "core/learning/thompson.hpp"

#include <stdexcept>

namespace swarm::core::learning {

int SelectThompson(const Thompson& /*rule*/, std::span<const math::BayesLinReg> arms,
                   const Eigen::Ref<const Eigen::VectorXd>& phi, math::Rng& rng,
                   DecisionWorkspace* ws) {
  const auto n = static_cast<Eigen::Index>(arms.size());
  if (n < 1) throw std::invalid_argument("SelectThompson: no arms");
  ws->value.resize(n);
  for (Eigen::Index a = 0; a < n; ++a) {
    ws->value[a] = arms[static_cast<std::size_t>(a)].SampleValue(phi, rng, &ws->solve);
  }
  Eigen::Index best = 0;
  ws->value.maxCoeff(&best);
  return static_cast<int>(best);
}

}  // namespace swarm::core::learning
