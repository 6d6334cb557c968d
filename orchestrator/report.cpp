#include "orchestrator/report.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "cli/data_path.hpp"
#include "idl/files/file_write.hpp"
#include "idl/files/run_stats.hpp"
#include "orchestrator/supervisor.hpp"

namespace swarm::orchestrator {

nlohmann::json MetricsJson(const RunReport& r) {
  nlohmann::json j = runfiles::RunMetricsToJson(r.metrics);
  j["ticks_per_second"] = r.ticks_per_second;
  j["transport"] = r.transport;
  j["processes"] = r.processes;
  j["restarts"] = r.restarts;
  j["wall_seconds"] = r.wall_seconds;
  j["policy"] = r.policy;
  j["learner_restarts"] = r.learner_restarts;
  j["world_restarts"] = r.world_restarts;
  j["agent_restarts"] = r.restarts - r.learner_restarts - r.world_restarts;
  j["interrupted"] = r.interrupted;
  j["failure"] = r.failure.empty() ? nlohmann::json() : nlohmann::json(r.failure);
  const Provenance& p = r.provenance;
  j["provenance"] = {{"scenario", p.scenario},
                     {"policy", p.policy},
                     {"seed", p.seed},
                     {"episodes", p.episodes},
                     {"transport", p.transport},
                     {"version", p.version},
                     {"git_describe",
                      p.git_describe.empty() ? nlohmann::json() : nlohmann::json(p.git_describe)},
                     {"config_fnv1a64", p.config_fnv1a64}};
  if (r.learner) {
    j["learner"] = {{"transitions", r.learner->stats.transitions},
                    {"train_steps", r.learner->stats.train_steps},
                    {"episodes_processed", r.learner->stats.episodes_processed},
                    {"incomplete_episodes", r.learner->stats.incomplete_episodes},
                    {"late_batches", r.learner->stats.late_batches},
                    {"final_version", r.learner->final_version},
                    {"models", r.learner->models},
                    {"dropped_samples", r.learner->dropped_samples},
                    {"dropped_by_reason", runfiles::DropCountsToJson(r.learner->dropped_by_reason)},
                    {"checkpoints", r.learner->checkpoints},
                    {"resumed", r.learner->resumed},
                    {"resumed_at_episode", r.learner->resumed_at_episode}};
  }
  if (r.dds) {
    j["dds"] = {
        {"domain_id", r.dds->domain_id},
        {"discovery_seconds", r.dds->discovery_seconds},
        {"tick_latency_p50_us", r.dds->tick_latency_p50_us},
        {"tick_latency_p99_us", r.dds->tick_latency_p99_us},
        {"tick_latency_max_us", r.dds->tick_latency_max_us},
        {"held_commands", r.dds->held_commands},
        {"missed_neighbour_states", r.dds->missed_neighbour_states},
        {"unresponsive_events", r.dds->unresponsive_events},
        {"dropped_samples", r.dds->dropped_samples},
        {"dropped_by_reason", runfiles::DropCountsToJson(r.dds->dropped_by_reason)},
        {"world_state_resends", r.dds->world_state_resends},
        {"safe_hold_robots", r.dds->safe_hold_robots},
        {"hung_agents_killed", r.dds->hung_agents_killed},
        {"network_isolation", r.dds->network_isolation},
        {"security", r.dds->security},
        {"security_setup_seconds", r.dds->security_setup_seconds},
        {"security_handshake_failures", r.dds->security_handshake_failures},
        {"mode", r.dds->mode},
        {"peak_world_state_readers", r.dds->peak_world_state_readers},
        {"peak_command_writers", r.dds->peak_command_writers},
    };
  }
  return j;
}

void WriteMetricsJson(const RunReport& r, const std::filesystem::path& path) {
  runfiles::WriteFileAtomically(path, MetricsJson(r).dump(2) + "\n");
}

bool RunPlotScript(const std::filesystem::path& exe_dir, const std::filesystem::path& out_dir,
                   const std::string& script_name, const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  const fs::path python = "/usr/bin/python3";
  const fs::path log = out_dir / "logs" / "plot.log";
  fs::create_directories(out_dir / "plots");
  fs::create_directories(out_dir / "logs");
  const fs::path script = cli::FindProjectFile(fs::path("tools") / script_name, exe_dir);
  if (!fs::exists(python) || script.empty()) {
    std::ofstream(log, std::ios::app) << "plot skipped: python3 or " << script_name
                                      << " missing\n";
    return false;
  }
  if (RunToCompletion({python.string(), "-c", "import matplotlib"}, log) != 0) {
    std::ofstream(log, std::ios::app) << "plot skipped: matplotlib not importable\n";
    return false;
  }
  std::vector<std::string> command{python.string(), fs::canonical(script).string()};
  command.insert(command.end(), args.begin(), args.end());
  return RunToCompletion(command, log) == 0;
}

bool PlotTrajectories(const std::filesystem::path& exe_dir, const std::filesystem::path& out_dir) {
  return RunPlotScript(exe_dir, out_dir, "plot_trajectories.py", {out_dir.string()});
}

bool PlotTrainingCurves(const std::filesystem::path& exe_dir,
                        const std::filesystem::path& out_dir) {
  return RunPlotScript(exe_dir, out_dir, "plot_formation.py", {"--run", out_dir.string()});
}

}  // namespace swarm::orchestrator
