#pragma once
/// The bandit agents of the Mushroom experiment (paper §VII-A) as one closed set (STYLE.md
/// principle 10): BNL-IDS, BNL-TS, Boot-TS, BNN-TS, uniform and greedy, all built from one
/// configuration so every method shares the network and training hyperparameters.

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <variant>

#include "core/learning/agent_diagnostics.hpp"
#include "core/learning/bnl_agent.hpp"
#include "core/learning/bnn_agent.hpp"
#include "core/learning/bootstrap_agent.hpp"
#include "core/learning/greedy_agent.hpp"
#include "core/learning/uniform_agent.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::learning {

enum class BanditAlgorithm { kBnlIds, kBnlTs, kBootTs, kBnnTs, kUniform, kGreedy };

/// "bnl-ids", "bnl-ts", "boot-ts", "bnn-ts", "uniform", "greedy".
std::string_view Name(BanditAlgorithm algorithm);
/// Inverse of Name; nullopt for an unknown name.
std::optional<BanditAlgorithm> ParseBanditAlgorithm(std::string_view name);

/// Everything that configures any of the agents. `model.network` and `model.nn_update_interval`
/// are used by every neural method.
struct BanditAgentConfig {
  BnlModelConfig model{};
  InformationDirected ids{};
  BootstrapConfig bootstrap{};
  BayesByBackpropConfig bnn{};
  EpsilonGreedy greedy{};
  /// Each action is played this many times, round robin, before the agent decides (>= 0).
  /// Riquelme et al. 2018 use 2; 25 (= the first network-update window of 50 steps) was chosen
  /// on tuning seeds: with 2, two unlucky poisonous "eats" make every method that trusts its
  /// posterior mean (IDS with lambda = 0.1 above all) stop eating for good.
  int initial_pulls{25};
};

/// Throws std::invalid_argument if a field is out of range.
void Validate(const BanditAgentConfig& config);

class BanditAgent {
 public:
  using Impl = std::variant<BnlAgent, BootstrapAgent, BnnAgent, GreedyAgent, UniformAgent>;

  /// Builds `algorithm` for contexts of context_dim and num_actions actions; network parameters
  /// are drawn from init_rng. `reserve` pre-allocates that many observations.
  BanditAgent(BanditAlgorithm algorithm, int context_dim, int num_actions,
              const BanditAgentConfig& config, math::Rng& init_rng, int reserve = 0);

  /// The action for context x (context_dim values): round robin during the initial pulls, then
  /// the algorithm's choice.
  int Act(const Eigen::Ref<const Eigen::VectorXf>& x, math::Rng& rng);
  /// Feeds back the reward of the action taken at x.
  void Observe(const Eigen::Ref<const Eigen::VectorXf>& x, int action, double reward,
               math::Rng& rng);
  AgentDiagnostics Diagnostics() const;
  BanditAlgorithm Algorithm() const { return algorithm_; }

 private:
  BanditAlgorithm algorithm_;
  int num_actions_;
  int initial_pulls_;
  int steps_{0};
  Impl impl_;
};

}  // namespace swarm::core::learning
