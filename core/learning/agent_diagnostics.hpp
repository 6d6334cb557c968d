#pragma once
/// Health figures of a bandit agent's networks, to detect training collapse (DESIGN.md §6).

namespace swarm::core::learning {

struct AgentDiagnostics {
  /// Hidden units of the feature (last hidden) layer that are zero on every stored context; for
  /// an ensemble, the worst member. 0 for agents without a network.
  int dead_units{0};
  /// Width of that layer (0 for agents without a network).
  int feature_units{0};
  /// Training steps skipped because a gradient was not finite.
  int nonfinite_steps{0};
};

}  // namespace swarm::core::learning
