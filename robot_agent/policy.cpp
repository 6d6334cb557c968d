#include "robot_agent/policy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/formation/safety_shield.hpp"

namespace swarm::robot_agent {

namespace cf = core::formation;
namespace cc = core::control;

PolicyDecision ConsensusPolicy::Decide(const PolicyInput& /*input*/, core::math::Rng& /*rng*/) {
  return {};
}

PolicyDecision ScriptedPolicy::Decide(const PolicyInput& input, core::math::Rng& /*rng*/) {
  const cf::BodyState& self = input.snapshot.bodies[input.robot_id];
  const cc::UnicycleLimits& limits = input.scenario.unicycle;

  // Smallest time to collision over all other bodies if the robot drives command u.
  auto time_to_collision = [&](const cc::UnicycleCommand& u) {
    const double t_c = cf::PredictedCollisionTime(input.snapshot, self, u, config.margin_m);
    return t_c <= config.horizon_s ? t_c : std::numeric_limits<double>::infinity();
  };
  if (!std::isfinite(time_to_collision(input.consensus))) return {};

  Eigen::Vector2d v_pref = input.consensus_velocity_mps;
  if (v_pref.norm() > limits.v_max_mps) v_pref *= limits.v_max_mps / v_pref.norm();
  auto cost = [&](const cc::UnicycleCommand& u) {
    const Eigen::Vector2d v = cc::HeadingVelocity(self.heading_rad + u.dpsi_rad, u.v_mps);
    // A collision already under way (t_c = 0) costs as much as one a millisecond ahead.
    const double t_c = std::max(time_to_collision(u), 1e-3);
    return (v - v_pref).norm() + config.safety_weight_m / t_c;
  };
  cc::UnicycleCommand best = input.consensus;
  double best_cost = cost(best);
  constexpr int kSpeeds = 5;
  constexpr int kTurns = 9;
  for (int s = 0; s < kSpeeds; ++s) {
    for (int h = 0; h < kTurns; ++h) {
      const cc::UnicycleCommand u{limits.v_max_mps * s / (kSpeeds - 1),
                                  limits.max_turn_rad * (2.0 * h / (kTurns - 1) - 1.0)};
      const double c = cost(u);
      if (c < best_cost) {
        best_cost = c;
        best = u;
      }
    }
  }
  PolicyDecision d;
  d.correction = cc::CorrectionFor(input.consensus, best);
  return d;
}

Policy MakePolicy(core::config::PolicyKind kind, const core::config::RunConfig& config,
                  bool frozen) {
  switch (kind) {
    case core::config::PolicyKind::kConsensus:
      return ConsensusPolicy{};
    case core::config::PolicyKind::kScripted:
      return ScriptedPolicy{config.scenario.scripted};
    case core::config::PolicyKind::kOrca:
      return OrcaPolicy{};
    case core::config::PolicyKind::kBnlIds:
    case core::config::PolicyKind::kBnlTs:
    case core::config::PolicyKind::kDqn:
      return LearnedPolicy(config, kind, frozen);
  }
  return ConsensusPolicy{};
}

PolicyDecision Decide(Policy& policy, const PolicyInput& input, core::math::Rng& rng) {
  return std::visit([&](auto& p) { return p.Decide(input, rng); }, policy);
}

void EndEpisode(Policy& policy, const PolicyInput& final_input) {
  if (auto* learned = std::get_if<LearnedPolicy>(&policy)) learned->EndEpisode(final_input);
}

}  // namespace swarm::robot_agent
