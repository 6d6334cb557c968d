#include "core/formation/safety_shield.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/control/consensus.hpp"
#include "core/control/time_to_collision.hpp"

namespace swarm::core::formation {
namespace {

const BodyState& FindBody(const WorldSnapshot& snapshot, int robot_id) {
  const auto self = std::find_if(snapshot.bodies.begin(), snapshot.bodies.end(),
                                 [&](const BodyState& b) { return b.id == robot_id; });
  if (self == snapshot.bodies.end()) {
    throw std::invalid_argument("ShieldAction: robot is not a body of the snapshot");
  }
  return *self;
}

// Teammate j's consensus command u_j (Eq. 13-14) from the snapshot's states of its in-neighbours.
control::UnicycleCommand ConsensusCommandOf(const config::ScenarioConfig& scenario,
                                            const ScenarioLayout& layout,
                                            const WorldSnapshot& snapshot, int j) {
  const RobotLayout& me = layout.robots[static_cast<std::size_t>(j)];
  std::vector<control::NeighbourTerm> terms;
  for (const InNeighbour& n : me.in_neighbours) {
    const BodyState& b = snapshot.bodies[static_cast<std::size_t>(n.robot_id)];
    terms.push_back({b.p_m, b.v_mps, n.d_m, n.a});
  }
  const BodyState& self = snapshot.bodies[static_cast<std::size_t>(j)];
  const Eigen::Vector2d v = control::FormationVelocity(scenario.consensus, self.p_m, me.goal_m, terms);
  return control::CartesianToUnicycle(scenario.unicycle, self.heading_rad, v);
}

// Collision time of `command` against the forecast bodies (current velocities without one).
double CollisionTime(const WorldSnapshot& snapshot, const BodyState& self,
                     const control::UnicycleCommand& command, double margin_m,
                     const BodyForecast* forecast) {
  return forecast ? PredictedCollisionTime(snapshot, self, command, margin_m, *forecast)
                  : PredictedCollisionTime(snapshot, self, command, margin_m);
}

}  // namespace

BodyForecast ForecastBodies(const config::ScenarioConfig& scenario, const ScenarioLayout& layout,
                            const WorldSnapshot& snapshot, int self_id, const ActionSet& actions) {
  if (static_cast<int>(snapshot.bodies.size()) != layout.BodyCount()) {
    throw std::invalid_argument("ForecastBodies: the snapshot does not match the scenario");
  }
  BodyForecast f;
  f.tick_s = scenario.dt_s;
  f.tick_v_mps.resize(snapshot.bodies.size());
  for (const BodyState& b : snapshot.bodies) f.v_mps.push_back(b.v_mps);
  for (int j = 0; j < layout.robot_count; ++j) {
    if (j == self_id) continue;
    const BodyState& b = snapshot.bodies[static_cast<std::size_t>(j)];
    const control::UnicycleCommand u = ConsensusCommandOf(scenario, layout, snapshot, j);
    f.v_mps[static_cast<std::size_t>(j)] = control::HeadingVelocity(b.heading_rad + u.dpsi_rad, u.v_mps);
    for (int a = 0; a < actions.Size(); ++a) {
      const control::UnicycleCommand c =
          control::CombineCommands(scenario.unicycle, u, actions.Correction(a));
      f.tick_v_mps[static_cast<std::size_t>(j)].push_back(
          control::HeadingVelocity(b.heading_rad + c.dpsi_rad, c.v_mps));
    }
  }
  return f;
}

double PredictedCollisionTime(const WorldSnapshot& snapshot, const BodyState& self,
                              const control::UnicycleCommand& command, double margin_m) {
  const Eigen::Vector2d v =
      control::HeadingVelocity(self.heading_rad + command.dpsi_rad, command.v_mps);
  double t = std::numeric_limits<double>::infinity();
  for (const BodyState& b : snapshot.bodies) {
    if (b.id == self.id) continue;
    t = std::min(t, control::TimeToCollision(b.p_m - self.p_m, b.v_mps - v,
                                             self.radius_m + b.radius_m + margin_m));
  }
  return t;
}

double PredictedCollisionTime(const WorldSnapshot& snapshot, const BodyState& self,
                              const control::UnicycleCommand& command, double margin_m,
                              const BodyForecast& forecast) {
  if (forecast.v_mps.size() != snapshot.bodies.size() ||
      forecast.tick_v_mps.size() != snapshot.bodies.size()) {
    throw std::invalid_argument("PredictedCollisionTime: one forecast per body of the snapshot");
  }
  const Eigen::Vector2d v =
      control::HeadingVelocity(self.heading_rad + command.dpsi_rad, command.v_mps);
  double t = std::numeric_limits<double>::infinity();
  for (const BodyState& b : snapshot.bodies) {
    if (b.id == self.id) continue;
    const std::size_t k = static_cast<std::size_t>(b.id);
    const Eigen::Vector2d d = b.p_m - self.p_m;
    const double reach = self.radius_m + b.radius_m + margin_m;
    t = std::min(t, control::TimeToCollision(d, forecast.v_mps[k] - v, reach));
    for (const Eigen::Vector2d& w : forecast.tick_v_mps[k]) {
      const double tw = control::TimeToCollision(d, w - v, reach);
      if (tw < forecast.tick_s) t = std::min(t, tw);
    }
  }
  return t;
}

ShieldChoice ShieldAction(const config::SafetyShieldConfig& shield, const WorldSnapshot& snapshot,
                          int robot_id, const control::UnicycleLimits& limits,
                          const control::UnicycleCommand& consensus, const ActionSet& actions,
                          const Eigen::Ref<const Eigen::VectorXd>& values, int chosen,
                          const BodyForecast* forecast) {
  const int n = actions.Size();
  if (values.size() != n) throw std::invalid_argument("ShieldAction: one value per action");
  if (chosen < 0 || chosen >= n) throw std::invalid_argument("ShieldAction: choice out of range");
  if (!shield.enabled) return {chosen, false};
  const BodyState& self = FindBody(snapshot, robot_id);
  auto collision_time = [&](int a) {
    return CollisionTime(snapshot, self,
                         control::CombineCommands(limits, consensus, actions.Correction(a)),
                         shield.margin_m, forecast);
  };
  const double chosen_t = collision_time(chosen);
  if (chosen_t >= shield.horizon_s) return {chosen, false, chosen_t};
  int best_safe = -1;
  int latest = 0;
  double latest_t = -1.0;
  for (int a = 0; a < n; ++a) {
    const double t = collision_time(a);
    if (t >= shield.horizon_s && (best_safe < 0 || values[a] > values[best_safe])) best_safe = a;
    if (t > latest_t) {
      latest_t = t;
      latest = a;
    }
  }
  return {best_safe >= 0 ? best_safe : latest, true, chosen_t};
}

int ConservativeAction(const config::SafetyShieldConfig& shield, const WorldSnapshot& snapshot,
                       int robot_id, const control::UnicycleLimits& limits,
                       const control::UnicycleCommand& consensus, const ActionSet& actions,
                       const BodyForecast* forecast) {
  const BodyState& self = FindBody(snapshot, robot_id);
  int best = 0;
  double best_t = -1.0;
  control::UnicycleCommand best_u;
  for (int a = 0; a < actions.Size(); ++a) {
    const control::UnicycleCommand u =
        control::CombineCommands(limits, consensus, actions.Correction(a));
    // Collisions beyond the horizon count as none: among safe actions the slowest wins.
    const double t = std::min(shield.horizon_s,
                              CollisionTime(snapshot, self, u, shield.margin_m, forecast));
    const bool better =
        t > best_t ||
        (t == best_t && (u.v_mps < best_u.v_mps ||
                         (u.v_mps == best_u.v_mps &&
                          std::abs(u.dpsi_rad) < std::abs(best_u.dpsi_rad))));
    if (better) {
      best = a;
      best_t = t;
      best_u = u;
    }
  }
  return best;
}

}  // namespace swarm::core::formation
