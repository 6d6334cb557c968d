#pragma once
/// Benchmark scenarios of the holonomic ORCA simulator (orca_sim.hpp) and a runner that measures
/// them. Units: world frame, m, m/s, s.
///
/// circle (RVO2's "Circle" benchmark): n discs evenly on a circle of radius R, each going to the
///   antipodal point; dt 0.25 s, neighbour distance 15 m, 10 neighbours, horizon 10 s, radius
///   1.5 m, max speed 2 m/s.
/// crossing: two squares of 4 discs (side 0.5 m: offsets (+-0.25, +-0.25)) centred at x = -5 m
///   and x = +5 m swap sides (10 m each); radius 0.1 m, max speed 1 m/s, dt 0.2 s. Chosen: horizon
///   2 s (10 steps), neighbour distance 5 m (>= horizon * closing speed 2 m/s + both radii, so
///   every disc that can be reached within the horizon is seen), 10 neighbours (all 7 others),
///   kSafe radius margin 0.02 m (10 % of r_A + r_B, as the circle default 0.3 m is of 3 m).
///
/// Preferred velocity (both, as in RVO2's examples): the vector to the goal, scaled to length 1
/// when longer, plus, when perturb > 0, an offset of uniform direction and length uniform in
/// [0, perturb) drawn per agent per step (angle first, then length) from the run's seeded Rng.
/// Done: every agent within its radius of its goal.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/control/orca.hpp"
#include "core/math/rng.hpp"

namespace swarm::core::control {

/// Stream id of the perturbation in DeriveSeed(seed, {kOrcaPerturbStream}).
inline constexpr std::uint64_t kOrcaPerturbStream = 0x0CA;

struct OrcaScenario {
  std::string name;
  OrcaConfig config;
  std::vector<OrcaBody> agents;          ///< at rest at their starts
  std::vector<Eigen::Vector2d> goals_m;  ///< one per agent
};

/// RVO2 "Circle": agent k at R (cos 2 pi k / n, sin 2 pi k / n). n >= 1, R >= 0 finite.
OrcaScenario MakeCircleScenario(int agents, double circle_radius_m);
/// The two-square crossing (8 agents).
OrcaScenario MakeCrossingScenario();

/// The preferred velocity rule of the file comment, written into v_pref_mps (one per agent).
void PreferredVelocities(std::span<const OrcaBody> agents, std::span<const Eigen::Vector2d> goals_m,
                         double perturb_mps, math::Rng& rng, std::span<Eigen::Vector2d> v_pref_mps);

/// True if every agent is within its radius of its goal.
bool AllAtGoal(std::span<const OrcaBody> agents, std::span<const Eigen::Vector2d> goals_m);

/// Pairwise clearance at one instant.
struct PairStats {
  double min_clearance_m{0.0};  ///< min over pairs of ||p_i - p_j|| - r_i - r_j; +inf if n < 2
  int overlapping_pairs{0};     ///< pairs with ||p_i - p_j|| < r_i + r_j
};
PairStats MeasurePairs(std::span<const OrcaBody> agents);

struct OrcaRunOptions {
  int max_steps{10000};      ///< > 0
  double perturb_mps{1e-4};  ///< >= 0 (RVO2's examples: 1e-4)
  std::uint64_t seed{1};
};

struct OrcaRunResult {
  int steps{0};  ///< steps simulated (stops at the first step after which all are done)
  bool finished{false};
  /// Min over the states after steps 1..steps and over pairs of the surface clearance
  /// ||p_i - p_j|| - r_i - r_j [m] (negative: overlap); +inf with fewer than 2 agents.
  double min_clearance_m{0.0};
  /// Sum over the states after steps 1..steps of the number of overlapping pairs.
  std::int64_t overlap_pair_steps{0};
  std::int64_t soft_relaxed{0};  ///< velocity programs that fell back to §4.4 (hard kept)
  std::int64_t all_relaxed{0};   ///< ... that relaxed every half-plane
  double step_seconds{0.0};      ///< wall time inside OrcaSimulator::Step only
  /// Where the agents got to, to say why a run that did not finish stopped short (a symmetric
  /// deadlock makes no progress; a slow crowd some): after the last step, the agents within
  /// their radius of their goals and the mean over all agents of ||p_i - goal_i|| [m]; and
  /// how much that mean fell over the last progress_window_steps steps [m] (the window is
  /// kProgressWindowSteps, or half the run when it is shorter).
  int agents_at_goal{0};
  double mean_goal_distance_m{0.0};
  double recent_progress_m{0.0};
  int progress_window_steps{0};
};

/// Steps over which OrcaRunResult::recent_progress_m is measured: 250 s at the circle's dt of
/// 0.25 s, in which a free disc at the preferred speed of 1 m/s covers 250 m.
inline constexpr int kProgressWindowSteps = 1000;

/// Runs the scenario until done or options.max_steps. `observer`, if set, sees the agents after
/// every step k (k = 0: the start). Deterministic given the seed. Throws std::invalid_argument for
/// invalid options or scenario.
OrcaRunResult RunOrcaScenario(
    const OrcaScenario& scenario, const OrcaRunOptions& options,
    const std::function<void(int step, std::span<const OrcaBody> agents)>& observer = {});

}  // namespace swarm::core::control
