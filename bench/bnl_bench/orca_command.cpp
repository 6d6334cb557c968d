#include "bench/bnl_bench/orca_command.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <span>
#include <stdexcept>
#include <string>

#include "bench/bnl_bench/bandit_command.hpp"
#include "bench/bnl_bench/bandit_report.hpp"
#include "core/control/orca_scenario.hpp"

namespace swarm::bench {
namespace {

namespace fs = std::filesystem;
namespace cc = core::control;

void CheckOptions(const OrcaOptions& o) {
  if (o.scenario != "circle" && o.scenario != "crossing") {
    throw UsageError("unknown scenario '" + o.scenario + "'; expected circle or crossing");
  }
  if (o.agents_given && o.agents < 1) {
    throw UsageError("--agents must be >= 1 (got " + std::to_string(o.agents) + ")");
  }
  if (o.scenario == "crossing" && o.agents_given && o.agents != 8) {
    throw UsageError("--agents: the crossing scenario has 8 agents (got " +
                     std::to_string(o.agents) + ")");
  }
  if (!std::isfinite(o.circle_radius_m) || o.circle_radius_m < 0.0) {
    throw UsageError("--circle-radius must be finite and >= 0");
  }
  if (!std::isfinite(o.perturb_mps) || o.perturb_mps < 0.0) {
    throw UsageError("--perturb must be finite and >= 0");
  }
  if (o.steps < 1) throw UsageError("--steps must be >= 1 (got " + std::to_string(o.steps) + ")");
  if (o.seed < 0) throw UsageError("--seed must be >= 0");
  if (o.out.empty()) throw UsageError("--out DIR is required");
}

// Appends x in the shortest form that reads back as the same double.
void AppendNumber(std::string* line, double x) {
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  line->append(buf, r.ptr);
}

void AppendNumber(std::string* line, int x) {
  char buf[16];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  line->append(buf, r.ptr);
}

nlohmann::json Settings(const OrcaOptions& o, const cc::OrcaConfig& c) {
  nlohmann::json s = {{"seed", o.seed},
                      {"perturb_mps", o.perturb_mps},
                      {"max_steps", o.steps},
                      {"time_step_s", c.time_step_s},
                      {"time_horizon_s", c.time_horizon_s},
                      {"neighbour_distance_m", c.neighbour_distance_m},
                      {"max_neighbours", c.max_neighbours},
                      {"max_speed_mps", c.max_speed_mps}};
  if (o.scenario == "circle") s["circle_radius_m"] = o.circle_radius_m;
  if (c.variant == cc::OrcaVariant::kSafe) {
    s["radius_margin_m"] = c.safety.radius_margin_m;
    s["guard_margin_m"] = c.safety.guard_margin_m;
    s["fallback_slack_mps"] = c.safety.fallback_slack_mps;
  }
  return s;
}

// Why a run stopped, as summary.json's "stopped" says it.
enum class Stop { kAllAtGoal, kDeadlock, kStepLimit };

// A deadlock: in the progress window the agents came on average less than the smallest radius
// closer to their goals (a disc at the preferred 1 m/s covers 250 m in the circle's window;
// the slowest unjamming ring measured, 16 discs with --perturb 0.01, still came 0.19 m closer
// per 1000 steps, so it is "deadlock" too until it opens, and then finishes).
Stop WhyStopped(const cc::OrcaRunResult& r, const cc::OrcaScenario& scenario) {
  if (r.finished) return Stop::kAllAtGoal;
  double smallest_radius = std::numeric_limits<double>::infinity();
  for (const cc::OrcaBody& a : scenario.agents) {
    smallest_radius = std::min(smallest_radius, a.radius_m);
  }
  return r.recent_progress_m < smallest_radius ? Stop::kDeadlock : Stop::kStepLimit;
}

const char* StopName(Stop stop) {
  switch (stop) {
    case Stop::kAllAtGoal:
      return "all at goal";
    case Stop::kDeadlock:
      return "deadlock";
    case Stop::kStepLimit:
      return "step limit";
  }
  return "?";
}

// The lines printed under the result when the agents did not all arrive.
std::string StopExplanation(Stop stop, const cc::OrcaRunResult& r, int agents, const OrcaOptions& o,
                            double dt_s) {
  char line[1024];
  std::snprintf(line, sizeof line,
                "orca: not finished after %d steps (--steps %d): %d of %d agents at their goals, "
                "the agents %.3g m from them on average, %.3g m closer than %d steps before\n",
                r.steps, o.steps, r.agents_at_goal, agents, r.mean_goal_distance_m,
                r.recent_progress_m, r.progress_window_steps);
  std::string text = line;
  if (stop == Stop::kStepLimit) return text + "orca: they are still moving: pass more --steps\n";
  // A perturbation of uniform direction and length in [0, P) has a sideways component of
  // variance P^2 / 6 per step; its random walk over S steps moves a disc about dt P sqrt(S / 6).
  const double drift_m = dt_s * o.perturb_mps * std::sqrt(r.steps / 6.0);
  std::snprintf(line, sizeof line,
                "orca: a symmetric deadlock: ORCA avoids collisions but does not promise progress, "
                "and discs that meet in a ring all press towards its centre, each held by its "
                "neighbours' half-planes. The perturbation (--perturb %g m/s, redrawn every step) "
                "moves a disc sideways only by chance, about dt P sqrt(steps / 6) = %.2g m here, "
                "short of the diameter it needs to slip past a neighbour. A larger --perturb "
                "often breaks the ring (on the default 200 m circle, seed 1, 0.1 finished 8 to "
                "100 discs in under 2700 steps; smaller circles jam harder: "
                "docs/results/orca.md)\n",
                o.perturb_mps, drift_m);
  return text + line;
}

}  // namespace

CLI::App* AddOrcaCommand(CLI::App& app, OrcaOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "orca", "Holonomic ORCA benchmark (van den Berg et al. 2011), plain or overlap-free");
  cmd->add_option("--scenario", o->scenario, "circle | crossing")->required();
  cmd->add_option_function<int>(
      "--agents",
      [o](const int& n) {
        o->agents = n;
        o->agents_given = true;
      },
      "circle: number of discs (default 250); crossing: 8");
  cmd->add_option("--circle-radius", o->circle_radius_m, "circle: start radius [m]")
      ->capture_default_str();
  cmd->add_option("--perturb", o->perturb_mps, "preferred-velocity perturbation bound [m/s]")
      ->capture_default_str();
  cmd->add_option("--steps", o->steps, "at most this many steps (stops when all are at goal)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the perturbation")->capture_default_str();
  cmd->add_flag("--plain", o->plain, "plain ORCA (the paper) instead of the overlap-free variant");
  cmd->add_option("--out", o->out, "output directory (created)")->required();
  return cmd;
}

int RunOrcaCommand(const OrcaOptions& o) {
  CheckOptions(o);
  cc::OrcaScenario scenario = o.scenario == "circle"
                                  ? cc::MakeCircleScenario(o.agents, o.circle_radius_m)
                                  : cc::MakeCrossingScenario();
  scenario.config.variant = o.plain ? cc::OrcaVariant::kPlain : cc::OrcaVariant::kSafe;
  cc::OrcaRunOptions run;
  run.max_steps = o.steps;
  run.perturb_mps = o.perturb_mps;
  run.seed = static_cast<std::uint64_t>(o.seed);

  fs::create_directories(o.out);
  const fs::path csv_path = fs::path(o.out) / "trajectories.csv";
  std::ofstream csv(csv_path, std::ios::binary);
  if (!csv) throw std::runtime_error("cannot write " + csv_path.string());
  csv << "step,t,id,x,y\n";
  std::string line;
  const double dt = scenario.config.time_step_s;
  const cc::OrcaRunResult r =
      cc::RunOrcaScenario(scenario, run, [&](int step, std::span<const cc::OrcaBody> agents) {
        for (std::size_t i = 0; i < agents.size(); ++i) {
          line.clear();
          AppendNumber(&line, step);
          line += ',';
          AppendNumber(&line, step * dt);
          line += ',';
          AppendNumber(&line, static_cast<int>(i));
          line += ',';
          AppendNumber(&line, agents[i].p_m.x());
          line += ',';
          AppendNumber(&line, agents[i].p_m.y());
          line += '\n';
          csv << line;
        }
      });
  csv.close();
  if (!csv) throw std::runtime_error("error while writing " + csv_path.string());

  const int n = static_cast<int>(scenario.agents.size());
  const Stop stop = WhyStopped(r, scenario);
  const double rate =
      r.step_seconds > 0.0 ? static_cast<double>(r.steps) * n / r.step_seconds : 0.0;
  nlohmann::json summary = {{"scenario", o.scenario},
                            {"agents", n},
                            {"variant", o.plain ? "plain" : "safe"},
                            {"steps", r.steps},
                            {"finished", r.finished},
                            {"min_pair_distance_definition",
                             "min over steps 1..steps and pairs of ||p_i - p_j|| - r_i - r_j [m]"},
                            {"overlap_pair_steps", r.overlap_pair_steps},
                            {"agent_steps_per_second", rate},
                            {"step_seconds", r.step_seconds},
                            {"soft_relaxed_programs", r.soft_relaxed},
                            {"all_relaxed_programs", r.all_relaxed},
                            {"stopped", StopName(stop)},
                            {"agents_at_goal", r.agents_at_goal},
                            {"mean_goal_distance_m", r.mean_goal_distance_m},
                            {"recent_progress_m", r.recent_progress_m},
                            {"progress_window_steps", r.progress_window_steps},
                            {"config", Settings(o, scenario.config)}};
  // JSON has no infinity: with one agent there is no pair.
  summary["min_pair_distance"] =
      std::isfinite(r.min_clearance_m) ? nlohmann::json(r.min_clearance_m) : nlohmann::json();
  WriteJson(summary, fs::path(o.out) / "summary.json");
  std::printf(
      "orca %s %s agents=%d steps=%d finished=%s min_pair_distance=%.4g overlap_pair_steps=%lld "
      "agent_steps_per_second=%.3g\n",
      o.scenario.c_str(), o.plain ? "plain" : "safe", n, r.steps, r.finished ? "true" : "false",
      r.min_clearance_m, static_cast<long long>(r.overlap_pair_steps), rate);
  if (stop != Stop::kAllAtGoal) std::fputs(StopExplanation(stop, r, n, o, dt).c_str(), stdout);
  return 0;
}

}  // namespace swarm::bench
