#include "core/control/orca_scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/control/orca_sim.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::control {
namespace {

// The scenarios' "done" rule for one agent: within its radius of its goal.
bool AtGoal(const OrcaBody& agent, const Eigen::Vector2d& goal_m) {
  return (agent.p_m - goal_m).squaredNorm() <= agent.radius_m * agent.radius_m;
}

double MeanGoalDistance(std::span<const OrcaBody> agents,
                        std::span<const Eigen::Vector2d> goals_m) {
  double sum = 0.0;
  for (std::size_t i = 0; i < agents.size(); ++i) sum += (agents[i].p_m - goals_m[i]).norm();
  return agents.empty() ? 0.0 : sum / static_cast<double>(agents.size());
}

// U[0, 1) from the top 53 bits: the same numbers with every standard library (as
// core/formation/scenario.cpp draws them).
double Uniform01(math::Rng& rng) { return math::UnitUniformFromBits(rng()); }

}  // namespace

OrcaScenario MakeCircleScenario(int agents, double circle_radius_m) {
  if (agents < 1) throw std::invalid_argument("MakeCircleScenario: agents must be >= 1");
  if (!std::isfinite(circle_radius_m) || circle_radius_m < 0.0) {
    throw std::invalid_argument("MakeCircleScenario: circle radius must be finite and >= 0");
  }
  OrcaScenario s;
  s.name = "circle";
  s.config.time_step_s = 0.25;
  s.config.neighbour_distance_m = 15.0;
  s.config.max_neighbours = 10;
  s.config.time_horizon_s = 10.0;
  s.config.max_speed_mps = 2.0;
  for (int k = 0; k < agents; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / agents;
    const Eigen::Vector2d p = circle_radius_m * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    s.agents.push_back({p, Eigen::Vector2d::Zero(), 1.5, true});
    s.goals_m.push_back(-p);
  }
  return s;
}

OrcaScenario MakeCrossingScenario() {
  OrcaScenario s;
  s.name = "crossing";
  s.config.time_step_s = 0.2;
  s.config.neighbour_distance_m = 5.0;
  s.config.max_neighbours = 10;
  s.config.time_horizon_s = 2.0;
  s.config.max_speed_mps = 1.0;
  s.config.safety.radius_margin_m = 0.02;  // the circle's 10 % of r_A + r_B
  const Eigen::Vector2d offsets[] = {{0.25, 0.25}, {0.25, -0.25}, {-0.25, 0.25}, {-0.25, -0.25}};
  for (const double side : {-5.0, 5.0}) {
    for (const Eigen::Vector2d& o : offsets) {
      s.agents.push_back({Eigen::Vector2d(side, 0.0) + o, Eigen::Vector2d::Zero(), 0.1, true});
      s.goals_m.push_back(Eigen::Vector2d(-side, 0.0) + o);
    }
  }
  return s;
}

void PreferredVelocities(std::span<const OrcaBody> agents, std::span<const Eigen::Vector2d> goals_m,
                         double perturb_mps, math::Rng& rng,
                         std::span<Eigen::Vector2d> v_pref_mps) {
  for (std::size_t i = 0; i < agents.size(); ++i) {
    Eigen::Vector2d v = goals_m[i] - agents[i].p_m;
    const double length_sq = v.squaredNorm();
    if (length_sq > 1.0) v /= std::sqrt(length_sq);
    if (perturb_mps > 0.0) {
      const double angle = 2.0 * std::numbers::pi * Uniform01(rng);
      const double length = perturb_mps * Uniform01(rng);
      v += length * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    }
    v_pref_mps[i] = v;
  }
}

bool AllAtGoal(std::span<const OrcaBody> agents, std::span<const Eigen::Vector2d> goals_m) {
  for (std::size_t i = 0; i < agents.size(); ++i) {
    if (!AtGoal(agents[i], goals_m[i])) return false;
  }
  return true;
}

PairStats MeasurePairs(std::span<const OrcaBody> agents) {
  PairStats s;
  // Track the smallest (centre distance - sum of radii) through squared distances; one sqrt per
  // pair only when it can beat the current minimum.
  s.min_clearance_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (std::size_t j = i + 1; j < agents.size(); ++j) {
      const double r = agents[i].radius_m + agents[j].radius_m;
      const double d_sq = (agents[i].p_m - agents[j].p_m).squaredNorm();
      if (d_sq < r * r) ++s.overlapping_pairs;
      const double bound = s.min_clearance_m + r;  // clearance < min  <=>  d < min + r
      if (bound > 0.0 && d_sq >= bound * bound) continue;
      s.min_clearance_m = std::min(s.min_clearance_m, std::sqrt(d_sq) - r);
    }
  }
  return s;
}

OrcaRunResult RunOrcaScenario(
    const OrcaScenario& scenario, const OrcaRunOptions& options,
    const std::function<void(int step, std::span<const OrcaBody> agents)>& observer) {
  if (options.max_steps < 1) throw std::invalid_argument("RunOrcaScenario: max_steps must be >= 1");
  if (!std::isfinite(options.perturb_mps) || options.perturb_mps < 0.0) {
    throw std::invalid_argument("RunOrcaScenario: perturbation must be finite and >= 0");
  }
  if (scenario.goals_m.size() != scenario.agents.size()) {
    throw std::invalid_argument("RunOrcaScenario: one goal per agent needed");
  }
  OrcaSimulator sim(scenario.config, scenario.agents);
  math::Rng rng = math::MakeRng(options.seed, {kOrcaPerturbStream});
  std::vector<Eigen::Vector2d> v_pref(scenario.agents.size());
  OrcaRunResult result;
  result.min_clearance_m = std::numeric_limits<double>::infinity();
  if (observer) observer(0, sim.Agents());
  std::chrono::steady_clock::duration in_step{0};
  // mean_distance[k]: MeanGoalDistance after step k (k = 0: the start).
  std::vector<double> mean_distance{MeanGoalDistance(sim.Agents(), scenario.goals_m)};
  for (int k = 1; k <= options.max_steps; ++k) {
    PreferredVelocities(sim.Agents(), scenario.goals_m, options.perturb_mps, rng, v_pref);
    const auto start = std::chrono::steady_clock::now();
    sim.Step(v_pref);
    in_step += std::chrono::steady_clock::now() - start;
    result.steps = k;
    result.soft_relaxed += sim.LastStepStats().soft_relaxed;
    result.all_relaxed += sim.LastStepStats().all_relaxed;
    const PairStats pairs = MeasurePairs(sim.Agents());
    result.min_clearance_m = std::min(result.min_clearance_m, pairs.min_clearance_m);
    result.overlap_pair_steps += pairs.overlapping_pairs;
    if (observer) observer(k, sim.Agents());
    mean_distance.push_back(MeanGoalDistance(sim.Agents(), scenario.goals_m));
    if (AllAtGoal(sim.Agents(), scenario.goals_m)) {
      result.finished = true;
      break;
    }
  }
  result.step_seconds = std::chrono::duration<double>(in_step).count();
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) {
    if (AtGoal(sim.Agents()[i], scenario.goals_m[i])) ++result.agents_at_goal;
  }
  result.mean_goal_distance_m = mean_distance.back();
  result.progress_window_steps = std::min(kProgressWindowSteps, result.steps / 2);
  result.recent_progress_m =
      mean_distance[static_cast<std::size_t>(result.steps - result.progress_window_steps)] -
      mean_distance.back();
  return result;
}

}  // namespace swarm::core::control
