#include "robot_agent/orca_policy.hpp"

#include <algorithm>
#include <numbers>
#include <span>
#include <stdexcept>
#include <vector>

#include "core/control/orca.hpp"
#include "core/control/orca_neighbours.hpp"

namespace swarm::robot_agent {

namespace cf = core::formation;
namespace cc = core::control;

namespace {

// Hard half-planes of the arena walls (inner faces at x = +-w/2, y = +-h/2) and of the static
// boxes, for a robot at p with radius r.
std::vector<cc::HalfPlane> StaticPlanes(const core::config::ScenarioConfig& scenario,
                                        const Eigen::Vector2d& p, double r, double tau, double dt) {
  std::vector<cc::HalfPlane> planes;
  if (scenario.arena.walls) {
    const double hw = 0.5 * scenario.arena.width_m;
    const double hh = 0.5 * scenario.arena.height_m;
    planes.push_back(cc::StaticLineHalfPlane(p, r, {hw, 0.0}, {-1.0, 0.0}, tau, dt));
    planes.push_back(cc::StaticLineHalfPlane(p, r, {-hw, 0.0}, {1.0, 0.0}, tau, dt));
    planes.push_back(cc::StaticLineHalfPlane(p, r, {0.0, hh}, {0.0, -1.0}, tau, dt));
    planes.push_back(cc::StaticLineHalfPlane(p, r, {0.0, -hh}, {0.0, 1.0}, tau, dt));
  }
  for (const core::config::StaticBoxConfig& box : scenario.static_boxes) {
    const Eigen::Vector2d half = 0.5 * box.size_m;
    const Eigen::Vector2d closest = p.cwiseMax(box.center_m - half).cwiseMin(box.center_m + half);
    const Eigen::Vector2d away = p - closest;
    const double d = away.norm();
    // A centre inside the box is a collision already; there is no side to keep to.
    if (d > 0.0) planes.push_back(cc::StaticLineHalfPlane(p, r, closest, away / d, tau, dt));
  }
  return planes;
}

// The velocities a unicycle at heading psi can drive in one step (Eq. 15: turn by at most
// max_turn, then drive forwards) form the sector of the speed disc between the headings
// psi -+ max_turn. For max_turn < 90 degrees it is convex: the disc and two half-planes through the
// origin (left of the lower ray, right of the upper one). Wider turns are left unconstrained.
void AppendReachableSector(double psi, double max_turn, std::vector<cc::HalfPlane>* planes) {
  if (!(max_turn < 0.5 * std::numbers::pi)) return;
  const Eigen::Vector2d lower = cc::HeadingVelocity(psi - max_turn, 1.0);
  const Eigen::Vector2d upper = cc::HeadingVelocity(psi + max_turn, 1.0);
  planes->push_back({Eigen::Vector2d::Zero(), Eigen::Vector2d(-lower.y(), lower.x())});
  planes->push_back({Eigen::Vector2d::Zero(), Eigen::Vector2d(upper.y(), -upper.x())});
}

}  // namespace

PolicyDecision OrcaPolicy::Decide(const PolicyInput& input, core::math::Rng& /*rng*/) {
  const cf::BodyState& self = input.snapshot.bodies[input.robot_id];
  const cc::UnicycleLimits& limits = input.scenario.unicycle;
  const core::config::OrcaPolicyConfig& config = input.scenario.orca;
  const double v_max = limits.v_max_mps;

  cc::OrcaConfig orca;
  orca.time_horizon_s = config.time_horizon_s;
  orca.neighbour_distance_m = config.neighbour_distance_m;
  orca.max_neighbours = config.max_neighbours;
  orca.max_speed_mps = v_max;
  orca.time_step_s = input.scenario.dt_s;
  orca.variant = cc::OrcaVariant::kSafe;
  orca.safety.radius_margin_m = config.radius_margin_m;
  cc::Validate(orca);  // the policy config and the scenario's limits
  if (!(config.static_time_horizon_s > 0.0)) {
    throw std::invalid_argument("scenario.orca.static_time_horizon_s must be > 0");
  }

  Eigen::Vector2d v_pref = input.consensus_velocity_mps;
  if (v_pref.norm() > v_max) v_pref *= v_max / v_pref.norm();

  // Neighbours: the nearest within the neighbour distance, plus all a guard may need.
  double max_radius = 0.0;
  double max_speed = v_max;
  for (const cf::BodyState& b : input.snapshot.bodies) {
    max_radius = std::max(max_radius, b.radius_m);
    max_speed = std::max(max_speed, b.v_mps.norm());
  }
  cc::NeighbourSelection selection;
  selection.Reset(config.max_neighbours, config.neighbour_distance_m,
                  cc::GuardReach(orca, self.radius_m + max_radius, max_speed));
  for (const cf::BodyState& b : input.snapshot.bodies) {
    if (b.id != self.id) selection.Offer(b.id, (b.p_m - self.p_m).squaredNorm());
  }
  std::vector<cc::OrcaBody> neighbours;
  for (const cc::NeighbourSelection::Entry& e : selection.Finish()) {
    const cf::BodyState& b = input.snapshot.bodies[e.id];
    neighbours.push_back({b.p_m, b.v_mps, b.radius_m, b.kind == cf::BodyKind::kRobot});
  }
  const std::vector<cc::HalfPlane> statics = StaticPlanes(
      input.scenario, self.p_m, self.radius_m, config.static_time_horizon_s, orca.time_step_s);

  const cc::OrcaBody me{self.p_m, self.v_mps, self.radius_m, true};
  cc::OrcaWorkspace workspace;
  cc::OrcaVelocityResult r = cc::OrcaVelocity(orca, me, v_pref, neighbours, statics, &workspace);
  cc::UnicycleCommand u = input.consensus;
  // Nothing in the way: keep the consensus command exactly. Otherwise solve again over the
  // velocities the unicycle can drive this step and drive the answer.
  if (r.solution.outcome != cc::LpOutcome::kFeasible || r.solution.v_mps != v_pref) {
    const Eigen::Vector2d v_holonomic = r.solution.v_mps;
    std::vector<cc::HalfPlane> hard = statics;
    AppendReachableSector(self.heading_rad, limits.max_turn_rad, &hard);
    r = cc::OrcaVelocity(orca, me, v_pref, neighbours, hard, &workspace);
    u = cc::CartesianToUnicycle(limits, self.heading_rad, r.solution.v_mps);
    if (r.solution.v_mps.squaredNorm() == 0.0) {
      // The apex of the sector: no reachable velocity helps now. Stand and turn towards the
      // velocity ORCA wants (or the preferred one), to be able to drive it next step.
      const Eigen::Vector2d target = v_holonomic.squaredNorm() > 0.0 ? v_holonomic : v_pref;
      u = {0.0, cc::CartesianToUnicycle(limits, self.heading_rad, target).dpsi_rad};
    }
  }
  // Brake the velocity the unicycle will really drive until the hard half-planes hold (it may
  // differ from the answer by rounding, and the consensus command was not checked at all).
  const Eigen::Vector2d driven = cc::HeadingVelocity(self.heading_rad + u.dpsi_rad, u.v_mps);
  const std::span<const cc::HalfPlane> hard(workspace.planes.data(), r.hard_count);
  const Eigen::Vector2d braked = cc::ScaleIntoHalfPlanes(hard, driven);
  if (braked != driven) u.v_mps = braked.norm();

  PolicyDecision d;
  d.correction = cc::CorrectionFor(input.consensus, u);
  return d;
}

}  // namespace swarm::robot_agent
