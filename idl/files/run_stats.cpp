#include "idl/files/run_stats.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "idl/files/file_write.hpp"

namespace swarm::runfiles {

namespace {

nlohmann::json NullIfNotFinite(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

double NumberOr(const nlohmann::json& j, double if_null) {
  return j.is_null() ? if_null : j.get<double>();
}

}  // namespace

nlohmann::json RunMetricsToJson(const core::formation::RunMetrics& m) {
  return {
      {"episodes", m.episodes},
      {"success_rate", m.success_rate},
      {"collision_rate", m.collision_rate},
      {"timeout_rate", m.timeout_rate},
      {"mean_time_to_goal_s", NullIfNotFinite(m.mean_time_to_goal_s)},
      {"mean_formation_error_m", m.mean_formation_error_m},
      {"min_separation_m", NullIfNotFinite(m.min_separation_m)},
      {"ticks", m.ticks},
      {"held_commands", m.held_commands},
      {"mean_return", m.mean_return},
  };
}

core::formation::RunMetrics RunMetricsFromJson(const nlohmann::json& j) {
  core::formation::RunMetrics m;
  m.episodes = j.at("episodes").get<int>();
  m.success_rate = j.at("success_rate").get<double>();
  m.collision_rate = j.at("collision_rate").get<double>();
  m.timeout_rate = j.at("timeout_rate").get<double>();
  m.mean_time_to_goal_s =
      NumberOr(j.at("mean_time_to_goal_s"), std::numeric_limits<double>::quiet_NaN());
  m.mean_formation_error_m = j.at("mean_formation_error_m").get<double>();
  m.min_separation_m = NumberOr(j.at("min_separation_m"), std::numeric_limits<double>::infinity());
  m.ticks = j.at("ticks").get<std::int64_t>();
  m.held_commands = j.at("held_commands").get<std::uint64_t>();
  m.mean_return = j.at("mean_return").get<double>();
  return m;
}

void WriteWorldRunStats(const WorldRunStats& s, const std::filesystem::path& path) {
  nlohmann::json j = {
      {"metrics", RunMetricsToJson(s.metrics)},
      {"loop_seconds", s.loop_seconds},
      {"ticks_per_second", s.ticks_per_second},
      {"discovery_seconds", s.discovery_seconds},
      {"tick_latency_p50_us", s.tick_latency_p50_us},
      {"tick_latency_p99_us", s.tick_latency_p99_us},
      {"tick_latency_max_us", s.tick_latency_max_us},
      {"held_commands", s.held_commands},
      {"missed_neighbour_states", s.missed_neighbour_states},
      {"mode", s.mode},
      {"peak_world_state_readers", s.peak_world_state_readers},
      {"peak_command_writers", s.peak_command_writers},
      {"latency_histogram_us", s.latency_histogram_us},
      {"world_starts", s.world_starts},
      {"unresponsive_events", s.unresponsive_events},
      {"dropped_samples", s.dropped_samples},
      {"dropped_by_reason", DropCountsToJson(s.dropped_by_reason)},
      {"world_state_resends", s.world_state_resends},
      {"unresponsive_at_end", s.unresponsive_at_end},
  };
  // Written after every episode, atomically: a reader (or a restarted world) never sees half a
  // file, and a failed write names the file and the reason (file_write.hpp).
  WriteFileAtomically(path, j.dump(2) + "\n");
}

WorldRunStats ReadWorldRunStats(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    WorldRunStats s;
    s.metrics = RunMetricsFromJson(j.at("metrics"));
    s.loop_seconds = j.at("loop_seconds").get<double>();
    s.ticks_per_second = j.at("ticks_per_second").get<double>();
    s.discovery_seconds = j.at("discovery_seconds").get<double>();
    s.tick_latency_p50_us = j.at("tick_latency_p50_us").get<double>();
    s.tick_latency_p99_us = j.at("tick_latency_p99_us").get<double>();
    s.tick_latency_max_us = j.at("tick_latency_max_us").get<double>();
    s.held_commands = j.at("held_commands").get<std::uint64_t>();
    s.missed_neighbour_states = j.at("missed_neighbour_states").get<std::uint64_t>();
    s.mode = j.at("mode").get<std::string>();
    s.peak_world_state_readers = j.at("peak_world_state_readers").get<std::uint32_t>();
    s.peak_command_writers = j.at("peak_command_writers").get<std::uint32_t>();
    s.latency_histogram_us = j.at("latency_histogram_us").get<std::vector<std::uint64_t>>();
    s.world_starts = j.at("world_starts").get<std::uint32_t>();
    s.unresponsive_events = j.at("unresponsive_events").get<std::uint64_t>();
    s.dropped_samples = j.at("dropped_samples").get<std::uint64_t>();
    if (j.contains("dropped_by_reason")) {
      s.dropped_by_reason = DropCountsFromJson(j.at("dropped_by_reason"));
    }
    s.world_state_resends = j.at("world_state_resends").get<std::uint64_t>();
    s.unresponsive_at_end = j.at("unresponsive_at_end").get<std::vector<int>>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

}  // namespace swarm::runfiles
