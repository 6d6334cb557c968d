#pragma once
/// What an MDP agent's exploration did over an interval of training: how many distinct states
/// its episodes visited, how often it left the greedy action, and the spread of the quantities
/// its rule ranks by: the chosen action's epistemic variance zeta^2 (Eq. 7), intrinsic variance
/// rho^2 (Eq. 12), posterior noise estimate b/(a-1) and regret-information ratio Delta^p / I
/// (Eq. 9-11). `bnl-bench mdp` closes an interval at every evaluation
/// (bench/bnl_bench/exploration_csv.hpp), a swarm learning run every checkpoint interval of
/// episodes (orchestrator/exploration_report.hpp).

#include <array>
#include <cstdint>
#include <optional>
#include <unordered_set>
#include <vector>

namespace swarm::core::learning {

/// p10, p50 and p90 of one quantity over an interval's decisions (NaN where it had no finite
/// value: the rule does not compute it).
struct Percentiles {
  std::array<double, 3> p{};
};

struct ExplorationInterval {
  std::int64_t step{0};  ///< the training step that closes the interval
  /// Mean over the interval's finished episodes of the distinct discrete states each visited
  /// (NaN for an env without a discrete state, or no finished episode).
  double distinct_states_per_episode{0.0};
  double non_greedy_share{0.0};  ///< decisions whose action was not the greedy one / decisions
  Percentiles zeta2;
  Percentiles rho2;
  Percentiles noise_variance;
  Percentiles ratio;
};

/// The chosen action's statistics at one decision (NaN where the rule has none).
struct DecisionRecord {
  bool explored{false};  ///< the action differs from the greedy one
  double zeta2{0.0};
  double rho2{0.0};
  double noise_variance{0.0};
  double ratio{0.0};
};

/// Accumulates one interval at a time; O(decisions) memory per interval.
class ExplorationLog {
 public:
  void Decision(const DecisionRecord& d);
  /// The state the agent is in before its next decision (nullopt: the env has no discrete state).
  void Visit(std::optional<std::uint64_t> state_key);
  void EndEpisode();
  /// The interval's summary, closed at `step`; starts the next interval (an unfinished episode's
  /// states carry over to it).
  ExplorationInterval Close(std::int64_t step);

 private:
  std::vector<double> zeta2_, rho2_, noise_variance_, ratio_;
  std::int64_t decisions_{0};
  std::int64_t explored_{0};
  std::unordered_set<std::uint64_t> episode_states_;
  bool discrete_{false};
  double distinct_sum_{0.0};
  int episodes_{0};
};

}  // namespace swarm::core::learning
