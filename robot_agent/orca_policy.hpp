#pragma once
/// `orca`: ORCA (van den Berg, Guy, Lin, Manocha, "Reciprocal n-Body Collision Avoidance", 2011)
/// as a policy correction (Eq. 14) for a formation robot, a unicycle.
///
/// Every decision (world frame, m, m/s, s):
///  1. v_pref = the Eq. 13 consensus velocity, limited to v_max.
///  2. The bodies to avoid: the max_neighbours nearest within neighbour_distance_m, plus every one
///     close enough to be reached within a tick. Other formation robots (kRobot) run this policy
///     too and take half the responsibility (§4.2); scripted obstacles (kObstacle) do not react and
///     are avoided with full responsibility. Their velocity v^opt is the snapshot's.
///  3. Static constraints, hard: the four arena walls (touching one is a collision) and the static
///     boxes, each as the line tangent at its point closest to the robot (core/control/orca.hpp,
///     StaticLineHalfPlane, horizon static_time_horizon_s).
///  4. The kSafe ORCA velocity program (core/control/orca.hpp): tau half-planes with the combined
///     radius + radius_margin_m, hard one-step guards, §4.3 or the §4.4 fallback. If it returns
///     v_pref unchanged, nothing is in the way and the correction is zero.
///  5. Otherwise the program is solved again over the velocities the unicycle can drive this step
///     (Eq. 15: turn by at most max_turn, then drive forwards): the sector of the speed disc
///     between headings psi -+ max_turn, two more hard half-planes through the origin (convex for
///     max_turn < 90 degrees; wider turns are not constrained). The answer is converted with
///     CartesianToUnicycle (the conversion of the consensus command, Eq. 14-15), which drives it
///     exactly. At the sector's apex (v = 0) the robot stands and turns towards the holonomic
///     answer instead, so it is not stuck facing the wrong way.
///  6. The velocity the unicycle will drive, v [cos(psi + dpsi), sin(psi + dpsi)], is checked
///     against the hard half-planes and braked (v scaled down, heading kept) until it satisfies
///     every one that allows standing still. Each robot's guard against another robot allows its
///     half of the pair's one-step bound and both brake to it, so two ORCA robots never touch, and
///     neither does a robot and a wall. Against obstacles (which do not react) nothing is
///     guaranteed: a robot squeezed between two obstacle lanes narrower than itself is hit.
/// The correction is u minus the consensus command, as for the scripted policy. Deterministic
/// (the Rng is not used). Decide throws std::invalid_argument if scenario.orca is out of range.

#include "core/math/rng.hpp"
#include "robot_agent/policy_io.hpp"

namespace swarm::robot_agent {

/// Its parameters are the scenario's (core::config::OrcaPolicyConfig, YAML `scenario.orca`).
struct OrcaPolicy {
  PolicyDecision Decide(const PolicyInput& input, core::math::Rng& rng);
};

}  // namespace swarm::robot_agent
