#include "core/learning/q_policy_snapshot.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace swarm::core::learning {
namespace {

[[noreturn]] void Fail(const std::string& what) {
  throw std::invalid_argument("QPolicySnapshot: " + what);
}

}  // namespace

void Validate(const QPolicySnapshot& s) {
  try {
    math::Validate(s.support);
  } catch (const std::invalid_argument& e) {
    Fail(e.what());
  }
  if (s.num_actions < 1) Fail("num_actions must be >= 1");
  const std::vector<int>& sizes = s.network.layer_sizes;
  if (sizes.size() < 3) Fail("the network needs at least one hidden layer");
  std::size_t params = 0;
  for (std::size_t l = 0; l < sizes.size(); ++l) {
    if (sizes[l] < 1) Fail("layer size " + std::to_string(l) + " is < 1");
    if (l > 0) {
      params += static_cast<std::size_t>(sizes[l]) * static_cast<std::size_t>(sizes[l - 1]) +
                static_cast<std::size_t>(sizes[l]);
    }
  }
  // In 64 bits: num_actions and atoms may come from a file or the wire, and their int product
  // could overflow (undefined behaviour) before the comparison refuses them.
  if (std::int64_t{sizes.back()} != std::int64_t{s.num_actions} * s.support.atoms) {
    Fail("network output " + std::to_string(sizes.back()) + " != num_actions x atoms (" +
         std::to_string(s.num_actions) + " x " + std::to_string(s.support.atoms) + ")");
  }
  if (s.network.values.size() != params) {
    Fail("network has " + std::to_string(s.network.values.size()) + " parameters, expected " +
         std::to_string(params));
  }
  for (float v : s.network.values) {
    if (!std::isfinite(v)) Fail("non-finite network parameter");
  }
  if (!(s.discount >= 0.0 && s.discount <= 1.0)) Fail("discount must be in [0, 1]");
  const int d = sizes[sizes.size() - 2];
  if (s.prior.dim != d) {
    Fail("prior dimension " + std::to_string(s.prior.dim) + " != feature dimension " +
         std::to_string(d));
  }
  if (!s.posteriors.empty() && static_cast<int>(s.posteriors.size()) != s.num_actions) {
    Fail("needs 0 or num_actions posteriors, has " + std::to_string(s.posteriors.size()));
  }
  for (const math::BayesLinRegState& p : s.posteriors) {
    if (p.precision_cholesky.rows() != d || p.precision_cholesky.cols() != d ||
        p.phi_y.size() != d) {
      Fail("posterior sizes differ from the feature dimension " + std::to_string(d));
    }
  }
}

}  // namespace swarm::core::learning
