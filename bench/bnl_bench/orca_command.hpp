#pragma once
/// `bnl-bench orca`: the holonomic ORCA benchmark (core/control/orca_scenario.hpp), plain ORCA
/// (van den Berg et al. 2011) or the overlap-free kSafe variant (core/control/orca.hpp).
///
///   bnl-bench orca --scenario circle|crossing [--agents N] [--circle-radius R] [--perturb P]
///                  [--steps S] [--seed N] [--plain] --out DIR
///
/// Writes DIR/trajectories.csv (`step,t,id,x,y`: every agent after every step, step 0 = the start;
/// t = step * dt [s], x, y [m]; numbers in the shortest form that reads back exactly) and
/// DIR/summary.json: steps, finished, min_pair_distance (the smallest surface clearance
/// ||p_i - p_j|| - r_i - r_j [m] over pairs and over the states after steps 1..steps; negative
/// means overlap; null with one agent), overlap_pair_steps (pairs with ||p_i - p_j|| < r_i + r_j,
/// summed over those states), agent_steps_per_second (agents * steps / time spent in the
/// simulator's Step, single thread), scenario, agents, variant (plain|safe) and the settings;
/// and why the run stopped: "stopped" (all at goal | deadlock | step limit), agents_at_goal,
/// mean_goal_distance_m, recent_progress_m and progress_window_steps (OrcaRunResult). A run that
/// did not finish says why on stdout, under the result line: a deadlock (progress over the
/// window below the smallest agent radius) with its mechanism and the --perturb that breaks it,
/// or agents still moving when --steps ran out.

#include <CLI/CLI.hpp>
#include <string>

namespace swarm::bench {

/// Command-line options of `bnl-bench orca`.
struct OrcaOptions {
  std::string scenario;
  int agents{250};  ///< circle: number of discs (RVO2's Circle: 250); crossing: always 8
  bool agents_given{false};
  double circle_radius_m{200.0};  ///< circle: radius of the start circle [m] (RVO2: 200)
  double perturb_mps{1e-4};       ///< preferred-velocity perturbation bound [m/s] (RVO2: 1e-4)
  int steps{10000};               ///< at most this many steps; stops early when done
  long long seed{1};
  bool plain{false};  ///< plain ORCA instead of the safe variant
  std::string out;
};

/// Registers the subcommand and its options on `app`; the options are written into *options.
CLI::App* AddOrcaCommand(CLI::App& app, OrcaOptions* options);

/// Runs the benchmark and returns 0. Throws UsageError (bad options) and std::runtime_error
/// (output not writable).
int RunOrcaCommand(const OrcaOptions& options);

}  // namespace swarm::bench
