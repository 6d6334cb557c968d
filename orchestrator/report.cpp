#include "orchestrator/report.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "orchestrator/supervisor.hpp"

namespace swarm::orchestrator {

namespace {

// JSON has no infinity (a single-body run has no separation): write null.
nlohmann::json Finite(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

}  // namespace

void WriteMetricsJson(const RunReport& r, const std::filesystem::path& path) {
  const core::formation::RunMetrics& m = r.metrics;
  nlohmann::json j = {
      {"episodes", m.episodes},
      {"success_rate", m.success_rate},
      {"collision_rate", m.collision_rate},
      {"timeout_rate", m.timeout_rate},
      {"mean_time_to_goal_s", m.mean_time_to_goal_s},
      {"mean_formation_error_m", m.mean_formation_error_m},
      {"min_separation_m", Finite(m.min_separation_m)},
      {"ticks", m.ticks},
      {"ticks_per_second", r.ticks_per_second},
      {"transport", r.transport},
      {"processes", r.processes},
      {"restarts", r.restarts},
      {"held_commands", m.held_commands},
      {"mean_return", m.mean_return},
      {"wall_seconds", r.wall_seconds},
  };
  if (r.dds) {
    j["dds"] = {
        {"domain_id", r.dds->domain_id},
        {"discovery_seconds", r.dds->discovery_seconds},
        {"tick_latency_p50_us", r.dds->tick_latency_p50_us},
        {"tick_latency_p99_us", r.dds->tick_latency_p99_us},
        {"tick_latency_max_us", r.dds->tick_latency_max_us},
        {"held_commands", r.dds->held_commands},
        {"mode", r.dds->mode},
        {"peak_world_state_readers", r.dds->peak_world_state_readers},
        {"peak_command_writers", r.dds->peak_command_writers},
    };
  }
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

bool PlotTrajectories(const std::filesystem::path& exe_dir, const std::filesystem::path& out_dir) {
  namespace fs = std::filesystem;
  const fs::path python = "/usr/bin/python3";
  const fs::path log = out_dir / "logs" / "plot.log";
  fs::create_directories(out_dir / "plots");
  // bin/ sits in build*/ at the top of the source tree, or in an install prefix with share/.
  const std::vector<fs::path> candidates = {
      exe_dir / ".." / ".." / "tools" / "plot_trajectories.py",
      exe_dir / ".." / "share" / "bnl-swarm" / "tools" / "plot_trajectories.py"};
  fs::path script;
  for (const fs::path& c : candidates) {
    if (fs::exists(c)) {
      script = c;
      break;
    }
  }
  if (!fs::exists(python) || script.empty()) {
    std::ofstream(log, std::ios::app) << "plot skipped: python3 or plot_trajectories.py missing\n";
    return false;
  }
  if (RunToCompletion({python.string(), "-c", "import matplotlib"}, log) != 0) {
    std::ofstream(log, std::ios::app) << "plot skipped: matplotlib not importable\n";
    return false;
  }
  return RunToCompletion({python.string(), fs::canonical(script).string(), out_dir.string()},
                         log) == 0;
}

}  // namespace swarm::orchestrator
