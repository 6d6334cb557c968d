#include "core/learning/bandit_agent.hpp"

#include <array>
#include <stdexcept>
#include <utility>

namespace swarm::core::learning {
namespace {

constexpr std::array<std::pair<BanditAlgorithm, std::string_view>, 6> kNames{{
    {BanditAlgorithm::kBnlIds, "bnl-ids"},
    {BanditAlgorithm::kBnlTs, "bnl-ts"},
    {BanditAlgorithm::kBootTs, "boot-ts"},
    {BanditAlgorithm::kBnnTs, "bnn-ts"},
    {BanditAlgorithm::kUniform, "uniform"},
    {BanditAlgorithm::kGreedy, "greedy"},
}};

BanditAgent::Impl MakeImpl(BanditAlgorithm algorithm, int dim, int actions,
                           const BanditAgentConfig& c, math::Rng& rng, int reserve) {
  Validate(c);
  const NetworkTrainingConfig& net = c.model.network;
  const int interval = c.model.nn_update_interval;
  switch (algorithm) {
    case BanditAlgorithm::kBnlIds:
      return BnlAgent(dim, actions, c.model, c.ids, rng, reserve);
    case BanditAlgorithm::kBnlTs:
      return BnlAgent(dim, actions, c.model, Thompson{}, rng, reserve);
    case BanditAlgorithm::kBootTs:
      return BootstrapAgent(dim, actions, net, interval, c.bootstrap, rng, reserve);
    case BanditAlgorithm::kBnnTs:
      return BnnAgent(dim, actions, net, interval, c.bnn, rng, reserve);
    case BanditAlgorithm::kGreedy:
      return GreedyAgent(dim, actions, net, interval, c.greedy, rng, reserve);
    case BanditAlgorithm::kUniform:
      return UniformAgent(actions);
  }
  throw std::invalid_argument("BanditAgent: unknown algorithm");
}

}  // namespace

std::string_view Name(BanditAlgorithm algorithm) {
  for (const auto& [a, name] : kNames) {
    if (a == algorithm) return name;
  }
  return "unknown";
}

std::optional<BanditAlgorithm> ParseBanditAlgorithm(std::string_view name) {
  for (const auto& [a, n] : kNames) {
    if (n == name) return a;
  }
  return std::nullopt;
}

void Validate(const BanditAgentConfig& config) {
  Validate(config.model);
  Validate(config.ids);
  Validate(config.bootstrap);
  Validate(config.bnn);
  Validate(config.greedy);
  if (config.initial_pulls < 0) throw std::invalid_argument("BanditAgentConfig: initial_pulls < 0");
}

BanditAgent::BanditAgent(BanditAlgorithm algorithm, int context_dim, int num_actions,
                         const BanditAgentConfig& config, math::Rng& init_rng, int reserve)
    : algorithm_(algorithm),
      num_actions_(num_actions),
      initial_pulls_(config.initial_pulls),
      impl_(MakeImpl(algorithm, context_dim, num_actions, config, init_rng, reserve)) {}

int BanditAgent::Act(const Eigen::Ref<const Eigen::VectorXf>& x, math::Rng& rng) {
  // The uniform policy needs no warm-up: it would only distort its own baseline.
  if (algorithm_ != BanditAlgorithm::kUniform && steps_ < initial_pulls_ * num_actions_) {
    return steps_ % num_actions_;
  }
  return std::visit([&](auto& agent) { return agent.Act(x, rng); }, impl_);
}

void BanditAgent::Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
                          math::Rng& rng) {
  ++steps_;
  std::visit([&](auto& agent) { agent.Observe(x, action, reward, rng); }, impl_);
}

AgentDiagnostics BanditAgent::Diagnostics() const {
  return std::visit([](const auto& agent) { return agent.Diagnostics(); }, impl_);
}

}  // namespace swarm::core::learning
