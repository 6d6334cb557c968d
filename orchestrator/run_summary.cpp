#include "orchestrator/run_summary.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "idl/files/run_stats.hpp"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;

std::string Printf(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// "45.0 %  (9 of 20)": the rate is count / episodes (core/formation/metrics.hpp).
std::string RateLine(double rate, int episodes) {
  const long count = std::lround(rate * episodes);
  return Printf("%5.1f %%", 100.0 * rate) + "  (" + std::to_string(count) + " of " +
         std::to_string(episodes) + ")";
}

std::uint64_t Count(const nlohmann::json& j, const char* object, const char* key) {
  if (!j.contains(object) || !j[object].is_object()) return 0;
  const nlohmann::json& o = j[object];
  return o.contains(key) && o[key].is_number_unsigned() ? o[key].get<std::uint64_t>() : 0;
}

std::string StringOr(const nlohmann::json& j, const char* key, const std::string& fallback) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : fallback;
}

// "20 episodes of formation_side, policy consensus, seed 1, over dds".
std::string Heading(const nlohmann::json& j, int episodes) {
  const nlohmann::json p = j.contains("provenance") ? j["provenance"] : nlohmann::json::object();
  std::string line = std::to_string(episodes) + (episodes == 1 ? " episode" : " episodes");
  if (p.contains("scenario")) line += " of " + p["scenario"].get<std::string>();
  line += ", policy " + StringOr(p, "policy", StringOr(j, "policy", "?"));
  if (p.contains("seed")) line += ", seed " + std::to_string(p["seed"].get<std::uint64_t>());
  return line + ", over " + StringOr(p, "transport", StringOr(j, "transport", "?"));
}

}  // namespace

std::string FormatRunSummary(const nlohmann::json& j) {
  const core::formation::RunMetrics m = runfiles::RunMetricsFromJson(j);
  std::vector<std::pair<std::string, std::string>> rows;
  rows.emplace_back("success", RateLine(m.success_rate, m.episodes));
  rows.emplace_back("collision", RateLine(m.collision_rate, m.episodes));
  rows.emplace_back("timeout", RateLine(m.timeout_rate, m.episodes));
  rows.emplace_back("time to goal", std::isnan(m.mean_time_to_goal_s)
                                        ? std::string("-        (no episode reached the goal)")
                                        : Printf("%.2f s", m.mean_time_to_goal_s) +
                                              "   (mean over the successful episodes)");
  rows.emplace_back("formation error",
                    Printf("%.3f m", m.mean_formation_error_m) + "  (mean over the episodes)");
  rows.emplace_back("min separation", std::isinf(m.min_separation_m)
                                          ? std::string("-        (a single body)")
                                          : Printf("%.3f m", m.min_separation_m) +
                                                "  (smallest clearance; < 0: discs overlapped)");
  rows.emplace_back("ticks/s", Printf("%.0f", j.value("ticks_per_second", 0.0)));
  const int restarts = j.value("restarts", 0);
  if (restarts > 0) {
    rows.emplace_back("restarts", std::to_string(restarts) + " (world " +
                                      std::to_string(j.value("world_restarts", 0)) + ", agents " +
                                      std::to_string(j.value("agent_restarts", 0)) + ", learner " +
                                      std::to_string(j.value("learner_restarts", 0)) + ")");
  }
  const std::uint64_t held =
      std::max<std::uint64_t>(m.held_commands, Count(j, "dds", "held_commands"));
  if (held > 0) rows.emplace_back("held commands", std::to_string(held));
  const std::uint64_t dropped =
      Count(j, "dds", "dropped_samples") + Count(j, "learner", "dropped_samples");
  if (dropped > 0) rows.emplace_back("dropped samples", std::to_string(dropped));

  std::ostringstream out;
  out << Heading(j, m.episodes) << "\n";
  for (const auto& [label, value] : rows) {
    out << "  " << label << std::string(17 - label.size(), ' ') << value << "\n";
  }
  if (j.value("interrupted", false)) {
    out << "interrupted: the figures cover the " << m.episodes << " finished episodes\n";
  }
  if (j.contains("failure") && j["failure"].is_string()) {
    out << "failed: the figures cover the " << m.episodes << " finished episodes\n";
  }
  const nlohmann::json p = j.contains("provenance") ? j["provenance"] : nlohmann::json::object();
  const std::string policy = StringOr(p, "policy", StringOr(j, "policy", ""));
  if (policy == "consensus" && m.episodes > 0 &&
      std::lround(m.collision_rate * m.episodes) == m.episodes) {
    out << "note: every episode collided. The consensus policy (Eq. 13) only keeps the formation "
           "and does not avoid obstacles; the policies that do are --policy scripted, --policy "
           "orca, and bnl-ids: swarm eval CONFIG --checkpoint models/bnl_ids_formation.ckpt "
           "--out DIR\n";
  }
  return out.str();
}

nlohmann::json ReadFinishedRunMetrics(const fs::path& run_dir) {
  std::string quoted = "'";  // appended, not "'" + ...: GCC 12 warns falsely (-Wrestrict)
  quoted += run_dir.string();
  quoted += "'";
  if (!fs::is_directory(run_dir)) throw NotAFinishedRun(quoted + " is not a folder");
  const fs::path path = run_dir / "metrics.json";
  std::ifstream in(path);
  if (!in) {
    throw NotAFinishedRun(quoted +
                          " is not a finished run folder: it has no metrics.json (written when "
                          "swarm run or swarm eval ends)");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    runfiles::RunMetricsFromJson(j);
  } catch (const nlohmann::json::exception& e) {
    throw NotAFinishedRun(path.string() + " does not hold a run's metrics (" + e.what() + ")");
  }
  return j;
}

}  // namespace swarm::orchestrator
