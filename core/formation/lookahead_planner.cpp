#include "core/formation/lookahead_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/control/time_to_collision.hpp"

namespace swarm::core::formation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A body that may come within reach of the robot during the horizon.
struct Threat {
  Eigen::Vector2d p_m;
  Eigen::Vector2d v_mps;
  const std::vector<Eigen::Vector2d>* tick_v_mps;  // teammates: the first tick's commands
  double reach_m;    // r_i + r_j + margin
  double radii_m;    // r_i + r_j
  double until_s;    // avoided up to this time (teammates: teammate_horizon_s)
  bool counts_clearance;  // its clearance enters the comfort cost (not an obstacle at rest)
};

struct Rollout {
  double contact_s{kInf};
  double cost_m{0.0};
  control::UnicycleCommand first;
};

// Distance [m] of a disc centre at p to the nearest arena wall face or static box; the caller
// compares it with the robot's radius plus margin. +infinity without walls and boxes.
double StaticDistance(const config::ScenarioConfig& scenario, const Eigen::Vector2d& p) {
  double d = kInf;
  if (scenario.arena.walls) {
    const double hw = 0.5 * scenario.arena.width_m;
    const double hh = 0.5 * scenario.arena.height_m;
    d = std::min({hw - p.x(), hw + p.x(), hh - p.y(), hh + p.y()});
  }
  for (const config::StaticBoxConfig& box : scenario.static_boxes) {
    const Eigen::Vector2d half = 0.5 * box.size_m;
    const Eigen::Vector2d closest = p.cwiseMax(box.center_m - half).cwiseMin(box.center_m + half);
    d = std::min(d, (p - closest).norm());
  }
  return d;
}

// Manoeuvre of the file comment: target heading phi until switch_tick, then resume_phi; speed.
struct Manoeuvre {
  double phi;
  double speed;
  int switch_tick;  // the first tick driven towards resume_phi (> ticks: none)
  double resume_phi;
};

Rollout RollOut(const config::ScenarioConfig& scenario, const BodyState& self,
                const Eigen::Vector2d& goal_m, const std::vector<Threat>& threats, int ticks,
                const Manoeuvre& m, const Eigen::Vector2d& p_ref) {
  const config::LookaheadPlannerConfig& c = scenario.lookahead;
  const double dt = scenario.dt_s;
  const double max_turn = scenario.unicycle.max_turn_rad;
  const double wall_reach = self.radius_m + c.margin_m;
  Rollout r;
  Eigen::Vector2d p = self.p_m;
  double psi = self.heading_rad;
  double clearance = kInf;
  double static_d = StaticDistance(scenario, p);
  bool arrived = false;
  for (int n = 1; n <= ticks; ++n) {
    const double t0 = (n - 1) * dt;
    Eigen::Vector2d w = Eigen::Vector2d::Zero();  // an arrived robot holds still
    if (!arrived) {
      const double phi = n < m.switch_tick ? m.phi : m.resume_phi;
      const double dpsi = std::clamp(control::WrapAngle(phi - psi), -max_turn, max_turn);
      psi = control::WrapAngle(psi + dpsi);
      if (n == 1) r.first = {m.speed, dpsi};
      w = control::HeadingVelocity(psi, m.speed);
    }
    for (const Threat& b : threats) {
      if (t0 >= b.until_s) continue;
      const Eigen::Vector2d rel = b.p_m + t0 * b.v_mps - p;
      const double t = control::TimeToCollision(rel, b.v_mps - w, b.reach_m);
      if (t < dt && t0 + t <= b.until_s) r.contact_s = std::min(r.contact_s, t0 + t);
      if (n == 1 && b.tick_v_mps != nullptr) {
        for (const Eigen::Vector2d& u : *b.tick_v_mps) {
          const double tu = control::TimeToCollision(rel, u - w, b.reach_m);
          if (tu < dt) r.contact_s = std::min(r.contact_s, tu);
        }
      }
      if (b.counts_clearance) {
        clearance = std::min(clearance, (rel + dt * (b.v_mps - w)).norm() - b.radii_m);
      }
    }
    p += dt * w;
    const double d = StaticDistance(scenario, p);
    // A wall or box within reach counts only while the robot comes closer to it.
    if (d < wall_reach && d < static_d) r.contact_s = std::min(r.contact_s, n * dt);
    static_d = d;
    if (r.contact_s < kInf) break;  // ticks are in time order: this is the first contact
    // The world's arrival rule: at a tick's end within the goal tolerance (then it stops).
    arrived = arrived || (p - goal_m).norm() <= scenario.goal_tolerance_m;
  }
  const double shortfall = std::max(0.0, 1.0 - clearance / c.comfort_m);
  r.cost_m = (arrived ? 0.0 : (p - p_ref).norm()) + c.clearance_weight_m * shortfall;
  return r;
}

}  // namespace

LookaheadPlan PlanLookahead(const config::ScenarioConfig& scenario, const WorldSnapshot& snapshot,
                            int robot_id, const Eigen::Vector2d& goal_m,
                            const Eigen::Vector2d& consensus_velocity_mps,
                            const control::UnicycleCommand& consensus,
                            const BodyForecast& forecast) {
  const std::size_t bodies = snapshot.bodies.size();
  if (robot_id < 0 || static_cast<std::size_t>(robot_id) >= bodies ||
      snapshot.bodies[static_cast<std::size_t>(robot_id)].kind != BodyKind::kRobot) {
    throw std::invalid_argument("PlanLookahead: robot_id is not a robot of the snapshot");
  }
  if (forecast.v_mps.size() != bodies || forecast.tick_v_mps.size() != bodies) {
    throw std::invalid_argument("PlanLookahead: one forecast per body of the snapshot");
  }
  const config::LookaheadPlannerConfig& c = scenario.lookahead;
  const BodyState& self = snapshot.bodies[static_cast<std::size_t>(robot_id)];
  const double v_max = scenario.unicycle.v_max_mps;
  const int ticks = std::max(1, static_cast<int>(std::ceil(c.horizon_s / scenario.dt_s - 1e-9)));
  const double horizon_s = ticks * scenario.dt_s;

  std::vector<Threat> threats;
  for (const BodyState& b : snapshot.bodies) {
    if (b.id == self.id) continue;
    const std::size_t k = static_cast<std::size_t>(b.id);
    const bool teammate = b.kind == BodyKind::kRobot;
    // An obstacle at rest (parked at the end of its path) is passed at zero margin and costs no
    // comfort: a goal beside it stays reachable.
    const bool resting = !teammate && forecast.v_mps[k].squaredNorm() == 0.0;
    Threat t{b.p_m, forecast.v_mps[k], teammate ? &forecast.tick_v_mps[k] : nullptr,
             self.radius_m + b.radius_m + (resting ? 0.0 : c.margin_m),
             self.radius_m + b.radius_m, teammate ? c.teammate_horizon_s : horizon_s, !resting};
    // Out of reach whatever either does within the horizon: leave it out.
    double fastest = std::max(forecast.v_mps[k].norm(), b.v_mps.norm());
    for (const Eigen::Vector2d& u : forecast.tick_v_mps[k]) fastest = std::max(fastest, u.norm());
    const double span = std::min(t.until_s, horizon_s) * (v_max + fastest);
    if ((b.p_m - self.p_m).norm() - t.reach_m - span > c.comfort_m) continue;
    threats.push_back(t);
    // A teammate may be dodging too: also avoid it at the velocity it drives now.
    if (teammate && b.v_mps != t.v_mps) {
      t.v_mps = b.v_mps;
      t.tick_v_mps = nullptr;
      threats.push_back(t);
    }
  }

  Eigen::Vector2d v_c = consensus_velocity_mps;
  if (v_c.norm() > v_max) v_c *= v_max / v_c.norm();
  const Eigen::Vector2d p_ref = self.p_m + horizon_s * v_c;

  LookaheadPlan best;
  best.contact_s = -1.0;
  auto offer = [&](const Manoeuvre& m) {
    const Rollout r = RollOut(scenario, self, goal_m, threats, ticks, m, p_ref);
    const bool better = r.contact_s > best.contact_s ||
                        (r.contact_s == best.contact_s && r.cost_m < best.cost_m);
    if (better) best = {r.first, r.contact_s, r.cost_m};
  };
  const double consensus_phi = v_c.squaredNorm() > 0.0 ? std::atan2(v_c.y(), v_c.x())
                                                       : self.heading_rad + consensus.dpsi_rad;
  offer({consensus_phi, std::clamp(consensus.v_mps, 0.0, v_max), ticks + 1, consensus_phi});
  if (best.contact_s == kInf) {
    // Nothing in the way of the consensus manoeuvre: keep the consensus command exactly.
    best.command = control::Clamp(scenario.unicycle, consensus);
    return best;
  }
  for (int k = 0; k < c.headings; ++k) {
    const double phi = self.heading_rad + 2.0 * std::numbers::pi * k / c.headings;
    for (int j = 0; j < c.speeds; ++j) {
      const double speed = v_max * j / (c.speeds - 1);
      // Standing, the robot only turns: every heading and leg gives the same positions, so the
      // same contact and cost, and the first of them (k = 0, no switch) would win the tie.
      if (j == 0 && k > 0) continue;
      const int legs = j == 0 ? 0 : c.detour_switches;
      // Held for the whole horizon, or a detour resuming the consensus heading part-way.
      for (int leg = 0; leg <= legs; ++leg) {
        const int switch_tick = leg == 0 ? ticks + 1 : 1 + leg * ticks / (c.detour_switches + 1);
        offer({phi, speed, switch_tick, consensus_phi});
      }
    }
  }
  return best;
}

}  // namespace swarm::core::formation
