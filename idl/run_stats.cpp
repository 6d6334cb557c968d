#include "idl/run_stats.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

namespace swarm::wire {

double Quantile(std::span<const double> values, double q) {
  if (values.empty()) return 0.0;
  if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("Quantile: q must be in [0, 1]");
  std::vector<double> v(values.begin(), values.end());
  // Nearest rank: the smallest value with at least q of the samples at or below it.
  const std::size_t rank = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank - 1), v.end());
  return v[rank - 1];
}

void WriteWorldRunStats(const WorldRunStats& s, const std::filesystem::path& path) {
  const core::formation::RunMetrics& m = s.metrics;
  nlohmann::json j = {
      {"episodes", m.episodes},
      {"success_rate", m.success_rate},
      {"collision_rate", m.collision_rate},
      {"timeout_rate", m.timeout_rate},
      {"mean_time_to_goal_s", m.mean_time_to_goal_s},
      {"mean_formation_error_m", m.mean_formation_error_m},
      // JSON has no infinity: a run with a single body reports null.
      {"min_separation_m", std::isfinite(m.min_separation_m) ? nlohmann::json(m.min_separation_m)
                                                             : nlohmann::json(nullptr)},
      {"ticks", m.ticks},
      {"held_commands_episodes", m.held_commands},
      {"mean_return", m.mean_return},
      {"loop_seconds", s.loop_seconds},
      {"ticks_per_second", s.ticks_per_second},
      {"discovery_seconds", s.discovery_seconds},
      {"tick_latency_p50_us", s.tick_latency_p50_us},
      {"tick_latency_p99_us", s.tick_latency_p99_us},
      {"tick_latency_max_us", s.tick_latency_max_us},
      {"held_commands", s.held_commands},
      {"mode", s.mode},
      {"peak_world_state_readers", s.peak_world_state_readers},
      {"peak_command_writers", s.peak_command_writers},
  };
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

WorldRunStats ReadWorldRunStats(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    WorldRunStats s;
    core::formation::RunMetrics& m = s.metrics;
    m.episodes = j.at("episodes").get<int>();
    m.success_rate = j.at("success_rate").get<double>();
    m.collision_rate = j.at("collision_rate").get<double>();
    m.timeout_rate = j.at("timeout_rate").get<double>();
    m.mean_time_to_goal_s = j.at("mean_time_to_goal_s").get<double>();
    m.mean_formation_error_m = j.at("mean_formation_error_m").get<double>();
    m.min_separation_m = j.at("min_separation_m").is_null()
                             ? std::numeric_limits<double>::infinity()
                             : j.at("min_separation_m").get<double>();
    m.ticks = j.at("ticks").get<std::int64_t>();
    m.held_commands = j.at("held_commands_episodes").get<std::uint64_t>();
    m.mean_return = j.at("mean_return").get<double>();
    s.loop_seconds = j.at("loop_seconds").get<double>();
    s.ticks_per_second = j.at("ticks_per_second").get<double>();
    s.discovery_seconds = j.at("discovery_seconds").get<double>();
    s.tick_latency_p50_us = j.at("tick_latency_p50_us").get<double>();
    s.tick_latency_p99_us = j.at("tick_latency_p99_us").get<double>();
    s.tick_latency_max_us = j.at("tick_latency_max_us").get<double>();
    s.held_commands = j.at("held_commands").get<std::uint64_t>();
    s.mode = j.at("mode").get<std::string>();
    s.peak_world_state_readers = j.at("peak_world_state_readers").get<std::uint32_t>();
    s.peak_command_writers = j.at("peak_command_writers").get<std::uint32_t>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

}  // namespace swarm::wire
