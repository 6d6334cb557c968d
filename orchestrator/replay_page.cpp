#include "orchestrator/replay_page.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/formation/action_set.hpp"
#include "core/formation/layout.hpp"
#include "idl/files/config_loader.hpp"
#include "idl/files/file_write.hpp"
#include "orchestrator/replay_page_template.hpp"
#include "world_sim/csv_rows.hpp"
#include "world_sim/run_recorder.hpp"

namespace swarm::orchestrator {

namespace fs = std::filesystem;
namespace cf = core::formation;

namespace {

// The placeholder of orchestrator/replay_page.html that the data replaces.
constexpr std::string_view kDataPlaceholder = "__REPLAY_DATA__";
// Its Content-Security-Policy connect-src: 'none' for replay.html, 'self' for the live view.
constexpr std::string_view kConnectPlaceholder = "__REPLAY_CONNECT_SRC__";

// One episode's arrays, as JSON number text: frames[(tick * bodies + id) * 3 + {0, 1, 2}] = x,
// y, heading; decisions[(tick * robots + id)] for ticks 0..ticks-1 ("null" when none).
struct EpisodeData {
  cf::EpisodeResult result;
  std::vector<std::string> frames;
  std::vector<std::string> kinds;  ///< per body: "0" robot, "1" obstacle
  std::vector<std::string> actions;
  std::vector<std::string> zeta;
  std::vector<std::string> gate;  ///< the epistemic gate: 1 closed, 0 open, null not judged
  std::size_t rows{0};  ///< trajectory rows seen
};

void AppendNumber(std::string* out, double x) {
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  out->append(buf, r.ptr);
}

// A finite number read from a CSV cell, written back in the shortest form that reads as the same
// double (the form the run files use, so normally the cell's own text).
std::string NumberText(const std::string& cell, const fs::path& file, int line) {
  double x = 0.0;
  const char* end = cell.data() + cell.size();
  const std::from_chars_result r = std::from_chars(cell.data(), end, x);
  if (cell.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(x)) {
    throw ReplayInputError(file.string() + ":" + std::to_string(line) + ": '" + cell +
                           "' is not a finite number");
  }
  std::string text;
  AppendNumber(&text, x);
  return text;
}

int IntCell(const std::string& cell, const fs::path& file, int line) {
  int x = 0;
  const char* end = cell.data() + cell.size();
  const std::from_chars_result r = std::from_chars(cell.data(), end, x);
  if (cell.empty() || r.ec != std::errc() || r.ptr != end) {
    throw ReplayInputError(file.string() + ":" + std::to_string(line) + ": '" + cell +
                           "' is not a whole number");
  }
  return x;
}

// world_sim::ForEachCsvRow, its errors as ReplayInputError (exit 2 for `swarm replay`).
template <typename RowFn>
void ReadCsv(const fs::path& path, std::string_view header, RowFn row) {
  try {
    world_sim::ForEachCsvRow(path, header, row);
  } catch (const ReplayInputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw ReplayInputError(e.what());
  }
}

void ReadTrajectories(const fs::path& path, int bodies, std::map<int, EpisodeData>* shown,
                      int last_shown) {
  ReadCsv(path, world_sim::kTrajectoriesHeader, [&](const std::vector<std::string>& c, int line) {
    if (c.size() != 9) {
      throw ReplayInputError(path.string() + ":" + std::to_string(line) + ": expected 9 fields");
    }
    const int episode = IntCell(c[0], path, line);
    if (episode > last_shown) return false;  // rows are in episode order
    const auto it = shown->find(episode);
    if (it == shown->end()) return true;
    EpisodeData& e = it->second;
    const int tick = IntCell(c[1], path, line);
    const int id = IntCell(c[2], path, line);
    if (tick < 0 || tick > e.result.ticks || id < 0 || id >= bodies) {
      throw ReplayInputError(
          path.string() + ":" + std::to_string(line) + ": tick " + std::to_string(tick) +
          " or body " + std::to_string(id) + " outside episode " + std::to_string(episode) + " (" +
          std::to_string(e.result.ticks) + " ticks, " + std::to_string(bodies) + " bodies)");
    }
    const std::size_t at = (static_cast<std::size_t>(tick) * bodies + id) * 3;
    e.frames[at] = NumberText(c[4], path, line);
    e.frames[at + 1] = NumberText(c[5], path, line);
    e.frames[at + 2] = NumberText(c[8], path, line);
    if (tick == 0) e.kinds[static_cast<std::size_t>(id)] = c[3] == "robot" ? "0" : "1";
    ++e.rows;
    return true;
  });
}

void ReadDecisions(const fs::path& path, int robots, std::map<int, EpisodeData>* shown,
                   int last_shown) {
  for (auto& [number, e] : *shown) {
    const std::size_t cells = static_cast<std::size_t>(e.result.ticks) * robots;
    e.actions.assign(cells, "null");
    e.zeta.assign(cells, "null");
    e.gate.assign(cells, "null");
  }
  ReadCsv(path, world_sim::kDecisionsHeader, [&](const std::vector<std::string>& c, int line) {
    if (c.size() != world_sim::kDecisionsFields) {
      throw ReplayInputError(path.string() + ":" + std::to_string(line) + ": expected " +
                                   std::to_string(world_sim::kDecisionsFields) + " fields");
    }
    const int episode = IntCell(c[0], path, line);
    if (episode > last_shown) return false;
    const auto it = shown->find(episode);
    if (it == shown->end()) return true;
    EpisodeData& e = it->second;
    const int tick = IntCell(c[1], path, line);
    const int id = IntCell(c[2], path, line);
    if (tick < 0 || tick >= e.result.ticks || id < 0 || id >= robots) {
      throw ReplayInputError(path.string() + ":" + std::to_string(line) +
                             ": tick or robot outside its episode");
    }
    const std::size_t at = static_cast<std::size_t>(tick) * robots + id;
    e.actions[at] = std::to_string(IntCell(c[3], path, line));
    if (!c[4].empty()) e.zeta[at] = NumberText(c[4], path, line);
    if (!c[9].empty()) e.gate[at] = c[9] == "1" ? "1" : "0";
    return true;
  });
}

void AppendArray(std::string* out, const std::vector<std::string>& items) {
  out->push_back('[');
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out->push_back(',');
    *out += items[i];
  }
  out->push_back(']');
}

void AppendFiniteOrNull(std::string* out, double x) {
  if (std::isfinite(x)) {
    AppendNumber(out, x);
  } else {
    *out += "null";
  }
}

std::string EpisodeJson(const EpisodeData& e, bool with_decisions) {
  const cf::EpisodeResult& r = e.result;
  std::string out = "{\"episode\":" + std::to_string(r.episode) + ",\"end\":\"" +
                    world_sim::EpisodeEndName(r.end) + "\",\"ticks\":" + std::to_string(r.ticks) +
                    ",\"collisions\":" + std::to_string(r.collisions) +
                    ",\"policy_version\":" + std::to_string(r.policy_version) +
                    ",\"time_to_goal_s\":";
  AppendFiniteOrNull(&out, r.time_to_goal_s);
  out += ",\"min_separation_m\":";
  AppendFiniteOrNull(&out, r.min_separation_m);
  out += ",\"mean_formation_error_m\":";
  AppendFiniteOrNull(&out, r.mean_formation_error_m);
  out += ",\"kinds\":";
  AppendArray(&out, e.kinds);
  out += ",\"frames\":";
  AppendArray(&out, e.frames);
  if (with_decisions) {
    out += ",\"actions\":";
    AppendArray(&out, e.actions);
    out += ",\"zeta\":";
    AppendArray(&out, e.zeta);
    out += ",\"gate\":";
    AppendArray(&out, e.gate);
  }
  out += '}';
  return out;
}

// Everything about the run but the episodes: scenario geometry, graph, action set, provenance.
nlohmann::json RunJson(const core::config::RunConfig& config, const cf::ScenarioLayout& layout,
                       const std::string& transport, bool with_decisions, int shown, int total) {
  const core::config::ScenarioConfig& s = config.scenario;
  nlohmann::json j;
  j["scenario"] = s.name;
  j["policy"] = std::string(core::config::PolicyKindName(config.run.policy));
  j["seed"] = std::to_string(config.run.seed);  // text: a uint64 is beyond JS integers
  j["transport"] = transport;
  j["episodes_shown"] = shown;
  j["episodes_total"] = total;
  j["dt_s"] = s.dt_s;
  j["max_steps"] = s.max_steps;
  j["arena"] = {
      {"width_m", s.arena.width_m}, {"height_m", s.arena.height_m}, {"walls", s.arena.walls}};
  j["near_miss_margin_m"] = s.near_miss_margin_m;
  j["goal_tolerance_m"] = s.goal_tolerance_m;
  j["obstacle_radius_m"] = s.obstacles.radius_m;
  j["boxes"] = nlohmann::json::array();
  for (const core::config::StaticBoxConfig& b : s.static_boxes) {
    j["boxes"].push_back(
        {{"center_m", {b.center_m.x(), b.center_m.y()}}, {"size_m", {b.size_m.x(), b.size_m.y()}}});
  }
  j["robots"] = nlohmann::json::array();
  j["edges"] = nlohmann::json::array();
  for (const cf::RobotLayout& r : layout.robots) {
    j["robots"].push_back({{"id", r.id},
                           {"formation", r.formation},
                           {"radius_m", r.radius_m},
                           {"goal_m", {r.goal_m.x(), r.goal_m.y()}}});
    // Edge (j, i): robot i receives robot j's state (a_ij > 0, Eq. 13).
    for (const cf::InNeighbour& n : r.in_neighbours) j["edges"].push_back({n.robot_id, r.id});
  }
  j["decisions"] = with_decisions;
  j["learned"] = core::config::IsLearned(config.run.policy);
  j["actions"] = nlohmann::json::array();
  if (with_decisions) {
    const cf::ActionSet actions(s.actions);
    for (int a = 0; a < actions.Size(); ++a) {
      j["actions"].push_back({actions.Correction(a).v_mps, actions.Correction(a).dpsi_rad});
    }
  }
  return j;
}

// The transport metrics.json names ("unknown" without one).
std::string TransportOf(const fs::path& run_dir) {
  std::ifstream metrics(run_dir / "metrics.json");
  if (!metrics) return "unknown";
  const nlohmann::json m = nlohmann::json::parse(metrics, nullptr, /*allow_exceptions=*/false);
  if (m.is_object() && m.contains("transport") && m["transport"].is_string()) {
    return m["transport"].get<std::string>();
  }
  return "unknown";
}

// JSON inside <script>: no '<' may appear, or "</script>" in a scenario name would end the block.
std::string ScriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out.push_back(c);
    }
  }
  return out;
}

// The template with its two slots filled: the data, and what the page may fetch (nothing, or its
// own origin for the live view's polling).
std::string FillTemplate(const std::string& data, bool may_fetch_own_origin) {
  std::string page(ReplayPageTemplate());
  const std::size_t connect = page.find(kConnectPlaceholder);
  if (connect == std::string::npos) {
    throw std::runtime_error("replay page template has no connect-src slot");
  }
  page.replace(connect, kConnectPlaceholder.size(), may_fetch_own_origin ? "'self'" : "'none'");
  const std::size_t at = page.find(kDataPlaceholder);
  if (at == std::string::npos) throw std::runtime_error("replay page template has no data slot");
  page.replace(at, kDataPlaceholder.size(), data);
  return page;
}

}  // namespace

std::string LiveReplayPage(const core::config::RunConfig& config, const std::string& transport) {
  const cf::ScenarioLayout layout = cf::BuildLayout(config.scenario);
  const std::string data =
      "{\"run\":" + ScriptSafe(RunJson(config, layout, transport, false, 0, 0).dump()) +
      ",\"episodes\":[],\"live\":true}";
  return FillTemplate(data, /*may_fetch_own_origin=*/true);
}

ReplayPageSummary WriteReplayPage(const fs::path& run_dir, int max_episodes) {
  if (max_episodes < 1) throw ReplayInputError("--episodes must be >= 1");
  if (!fs::is_directory(run_dir)) {
    throw ReplayInputError(run_dir.string() + " is not a run folder (no such directory)");
  }
  core::config::RunConfig config;
  try {
    config = runfiles::LoadRunConfig(run_dir / "config.yaml");
  } catch (const std::exception& e) {
    throw ReplayInputError(e.what());
  }
  const cf::ScenarioLayout layout = cf::BuildLayout(config.scenario);
  std::vector<cf::EpisodeResult> results;
  try {
    results = world_sim::ReadEpisodesCsv(run_dir / "episodes.csv");
  } catch (const std::exception& e) {
    throw ReplayInputError(e.what());
  }
  const int total = static_cast<int>(results.size());
  const int count = std::min(total, max_episodes);
  const int bodies = layout.BodyCount();
  std::map<int, EpisodeData> shown;
  std::vector<int> order;  // episode numbers in file order
  int last_shown = -1;
  for (int k = 0; k < count; ++k) {
    EpisodeData e;
    e.result = results[static_cast<std::size_t>(k)];
    e.frames.assign(static_cast<std::size_t>(e.result.ticks + 1) * bodies * 3, "");
    e.kinds.assign(static_cast<std::size_t>(bodies), "0");
    last_shown = std::max(last_shown, e.result.episode);
    order.push_back(e.result.episode);
    shown.emplace(e.result.episode, std::move(e));
  }
  const fs::path trajectories = run_dir / "trajectories.csv";
  ReadTrajectories(trajectories, bodies, &shown, last_shown);
  for (const auto& [number, e] : shown) {
    const std::size_t expected = static_cast<std::size_t>(e.result.ticks + 1) * bodies;
    if (e.rows != expected) {
      throw ReplayInputError(trajectories.string() + ": episode " + std::to_string(number) +
                             " has " + std::to_string(e.rows) + " rows, expected " +
                             std::to_string(expected) + " (" + std::to_string(e.result.ticks + 1) +
                             " ticks x " + std::to_string(bodies) + " bodies)");
    }
  }
  const fs::path decisions = run_dir / "decisions.csv";
  const bool with_decisions = fs::exists(decisions);
  if (with_decisions) ReadDecisions(decisions, layout.robot_count, &shown, last_shown);

  std::string data =
      "{\"run\":" +
      ScriptSafe(
          RunJson(config, layout, TransportOf(run_dir), with_decisions, count, total).dump()) +
      ",\"episodes\":[";
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0) data += ',';
    data += EpisodeJson(shown.at(order[k]), with_decisions);
  }
  data += "],\"live\":false}";

  const fs::path path = run_dir / "replay.html";
  runfiles::WriteFileAtomically(path, FillTemplate(data, /*may_fetch_own_origin=*/false));
  return {count, total, path};
}

}  // namespace swarm::orchestrator
