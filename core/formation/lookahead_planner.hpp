#pragma once
/// The lookahead planner: the epistemic gate's `lookahead` fallback (robot_agent/
/// learned_policy.hpp, issue 20), a unicycle-aware search over manoeuvres held for several ticks.
///
/// Why: ORCA, the other fallback, solves for one holonomic velocity per tick. Against an oncoming
/// obstacle its least-violating answer points backwards, which a unicycle cannot drive, so the
/// robot brakes in the obstacle's lane (docs/results/formation.md, "Issue 20 (session 32)").
/// Here every candidate is a path the unicycle can drive (Eq. 15), judged over seconds.
///
/// Manoeuvre (phi, s, m), world frame: each tick the robot turns towards its target heading by at
/// most max_turn, then drives at speed s (Eq. 15), for H = ceil(horizon_s / dt) ticks:
///   psi_n = psi_{n-1} + clamp(wrap(phi_n - psi_{n-1}), -max_turn, max_turn),
///   p_n   = p_{n-1} + dt s [cos psi_n, sin psi_n],
/// with phi_n = phi before tick m and phi_c from tick m on (a detour that resumes the consensus
/// heading phi_c, the heading of the Eq. 13 velocity). Once p_n is within goal_tolerance_m of the
/// robot's goal it has arrived (the world's rule) and holds still.
/// Candidates: `headings` targets psi_0 + 2 pi k / headings, times `speeds` speeds
/// v_max j / (speeds - 1), each held for the whole horizon (no switch) or resuming phi_c at
/// m = 1 + l H / (detour_switches + 1), l = 1..detour_switches; plus the consensus manoeuvre
/// (phi_c at the consensus command's speed, no switch). A manoeuvre held at one heading cannot
/// get round a body standing between the robot and its reference point within the horizon, so
/// standing still would be cheaper; the detours can.
///
/// Contact time T of a manoeuvre [s]: the first time it comes within margin_m of clearance of
///  - another body, each moving at its forecast velocity (BodyForecast::v_mps: obstacles at their
///    velocity, teammates at their consensus command and, since they may be dodging too, also at
///    their current velocity), within each tick exactly (the robot moves on a straight segment,
///    core/control/time_to_collision.hpp); teammates only up to teammate_horizon_s, and in the
///    first tick at every command they may send (tick_v_mps);
///  - an arena wall or a static box, at the end of each tick;
/// +infinity if none within the H ticks. An obstacle at rest (zero forecast velocity: parked at
/// the end of its path, or not yet started) is avoided at zero margin and left out of c_min
/// below, so that a goal beside a parked obstacle stays reachable.
/// Cost of a manoeuvre [m]: ||p_H - p_ref|| (0 if it arrives) + clearance_weight_m
/// max(0, 1 - c_min / comfort_m), where p_ref = p_0 + H dt v_c (v_c the Eq. 13 velocity limited
/// to v_max: where consensus would have taken the robot) and c_min the least clearance to a body
/// at the ends of its ticks.
/// Choice: if the consensus manoeuvre has no contact, the consensus command itself (nothing is in
/// the way: no correction, as ORCA returns v_pref); else the cheapest manoeuvre without contact;
/// if every one has a contact, the one whose contact comes last (ties: the cheaper, then the
/// earlier candidate). The command is the chosen manoeuvre's first tick. Deterministic, no state
/// between decisions.

#include <Eigen/Core>

#include "core/config/scenario_config.hpp"
#include "core/control/unicycle.hpp"
#include "core/formation/safety_shield.hpp"
#include "core/formation/types.hpp"

namespace swarm::core::formation {

/// What the planner chose, for diagnostics and tests.
struct LookaheadPlan {
  control::UnicycleCommand command;  ///< the first tick of the chosen manoeuvre
  double contact_s{0.0};             ///< T of the chosen manoeuvre [s] (+infinity: none)
  double cost_m{0.0};                ///< its cost [m]
};

/// The plan of robot `robot_id` at `snapshot` (file comment); goal_m is its goal [m],
/// consensus_velocity_mps its Eq. 13 velocity [m/s] and consensus its command, forecast as
/// ForecastBodies gives it (one entry per body).
/// Throws std::invalid_argument if robot_id is not a robot of the snapshot or the forecast does
/// not match it.
LookaheadPlan PlanLookahead(const config::ScenarioConfig& scenario, const WorldSnapshot& snapshot,
                            int robot_id, const Eigen::Vector2d& goal_m,
                            const Eigen::Vector2d& consensus_velocity_mps,
                            const control::UnicycleCommand& consensus,
                            const BodyForecast& forecast);

}  // namespace swarm::core::formation
