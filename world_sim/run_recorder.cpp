#include "world_sim/run_recorder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/formation/layout.hpp"
#include "idl/files/file_write.hpp"
#include "world_sim/csv_rows.hpp"

namespace swarm::world_sim {

namespace cf = core::formation;

namespace {

// The shortest text that reads back as the same double (std::to_chars): identical doubles give
// identical text, and it is several times faster than printf("%.17g") on large runs.
void AppendNumber(std::string* out, double x) {
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  out->append(buf, r.ptr);
}

// Decimal, as printf("%d") / std::to_string write it.
template <typename Int>
void AppendInteger(std::string* out, Int x) {
  char buf[24];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  out->append(buf, r.ptr);
}

// Room for one trajectory row: three ints (11 chars each), the kind, five shortest doubles (at
// most 24 chars each) and the commas.
constexpr std::size_t kMaxTrajectoryRow = 3 * 12 + 9 + 5 * 25;

// Row sizes the recorder reserves its episode buffers for (typical rows are 60-90 and 15-30
// bytes), and the most it reserves per buffer.
constexpr double kTypicalTrajectoryRowBytes = 80.0;
constexpr double kTypicalDecisionRowBytes = 24.0;
constexpr double kMaxReservedBytes = 64.0 * 1024 * 1024;

}  // namespace

// Formatted into a stack buffer and appended at once: one copy per row instead of one per field.
void AppendTrajectoryRow(std::string* out, const cf::WorldSnapshot& snapshot,
                         const cf::BodyState& body) {
  char buf[kMaxTrajectoryRow];
  char* const end = buf + sizeof buf;
  char* p = buf;
  auto field = [&p, end](auto x) { p = std::to_chars(p, end, x).ptr; };
  auto text = [&p, end](std::string_view t) {
    p = std::copy_n(t.data(), std::min<std::ptrdiff_t>(std::ssize(t), end - p), p);
  };
  field(snapshot.episode);
  text(",");
  field(snapshot.tick);
  text(",");
  field(body.id);
  text(body.kind == cf::BodyKind::kRobot ? ",robot" : ",obstacle");
  for (double x : {body.p_m.x(), body.p_m.y(), body.v_mps.x(), body.v_mps.y(), body.heading_rad}) {
    text(",");
    field(x);
  }
  out->append(buf, p);
}

std::string TrajectoryRow(const cf::WorldSnapshot& snapshot, const cf::BodyState& body) {
  std::string row;
  AppendTrajectoryRow(&row, snapshot, body);
  return row;
}

const char* EpisodeEndName(cf::EpisodeEnd end) {
  switch (end) {
    case cf::EpisodeEnd::kNone:
      return "none";
    case cf::EpisodeEnd::kSuccess:
      return "success";
    case cf::EpisodeEnd::kCollision:
      return "collision";
    case cf::EpisodeEnd::kTimeout:
      return "timeout";
  }
  return "none";
}

std::string EpisodeRow(const cf::EpisodeResult& e) {
  char head[64];
  std::snprintf(head, sizeof head, "%d,%s,%d", e.episode, EpisodeEndName(e.end), e.ticks);
  std::string row = head;
  for (double x : {e.time_to_goal_s, e.mean_formation_error_m, e.final_formation_error_m,
                   e.min_separation_m}) {
    row += ',';
    AppendNumber(&row, x);
  }
  char counts[64];
  std::snprintf(counts, sizeof counts, ",%d,%u,", e.collisions, e.held_commands);
  row += counts;
  AppendNumber(&row, e.mean_return);
  row += ',' + std::to_string(e.policy_version);
  return row;
}

void AppendDecisionRow(std::string* out, int episode, const cf::Command& c) {
  AppendInteger(out, episode);
  out->push_back(',');
  AppendInteger(out, c.tick);
  out->push_back(',');
  AppendInteger(out, c.robot_id);
  out->push_back(',');
  AppendInteger(out, c.action_index);
  out->push_back(',');
  if (!std::isnan(c.zeta)) AppendNumber(out, c.zeta);
  out->append(c.explored < 0 ? "," : c.explored > 0 ? ",1" : ",0");
  for (double x : {c.rho2, c.noise_variance, c.ratio}) {
    out->push_back(',');
    if (!std::isnan(x)) AppendNumber(out, x);
  }
  out->append(c.epistemic_gate < 0 ? "," : c.epistemic_gate > 0 ? ",1" : ",0");
}

std::string DecisionRow(int episode, const cf::Command& c) {
  std::string row;
  AppendDecisionRow(&row, episode, c);
  return row;
}

std::string EpisodeTimeRow(int episode, double wall_seconds) {
  std::string row = std::to_string(episode) + ',';
  AppendNumber(&row, wall_seconds);
  return row;
}

std::vector<cf::EpisodeResult> ReadEpisodesCsv(const std::filesystem::path& path) {
  std::vector<cf::EpisodeResult> out;
  ForEachCsvRow(path, kEpisodesHeader, [&](const std::vector<std::string>& f, int number) {
    try {
      if (f.size() != 11) throw std::invalid_argument("field count");
      cf::EpisodeResult e;
      e.episode = std::stoi(f[0]);
      e.end = f[1] == "success"     ? cf::EpisodeEnd::kSuccess
              : f[1] == "collision" ? cf::EpisodeEnd::kCollision
              : f[1] == "timeout"   ? cf::EpisodeEnd::kTimeout
                                    : cf::EpisodeEnd::kNone;
      e.ticks = std::stoi(f[2]);
      e.time_to_goal_s = std::stod(f[3]);
      e.mean_formation_error_m = std::stod(f[4]);
      e.final_formation_error_m = std::stod(f[5]);
      e.min_separation_m = std::stod(f[6]);
      e.collisions = std::stoi(f[7]);
      e.held_commands = static_cast<std::uint32_t>(std::stoul(f[8]));
      e.mean_return = std::stod(f[9]);
      e.policy_version = static_cast<std::uint32_t>(std::stoul(f[10]));
      out.push_back(e);
    } catch (const std::exception&) {
      throw std::runtime_error(path.string() + ":" + std::to_string(number) + ": malformed row");
    }
    return true;
  });
  return out;
}

RunRecorder::RunRecorder(const core::config::ScenarioConfig& scenario, const RecorderFiles& files)
    : accumulator_(cf::BuildLayout(scenario), scenario.dt_s) {
  if (files.trajectories) trajectories_.emplace(*files.trajectories, kTrajectoriesHeader, files.append);
  if (files.episodes) episodes_.emplace(*files.episodes, kEpisodesHeader, files.append);
  if (files.decisions) decisions_.emplace(*files.decisions, kDecisionsHeader, files.append);
  // Room for a full-length episode up front (capped), so the buffer is not grown and copied
  // again and again during the first episodes; pages are only touched as rows arrive.
  const cf::ScenarioLayout layout = cf::BuildLayout(scenario);
  const double ticks = static_cast<double>(scenario.max_steps) + 1.0;
  auto room = [ticks](double rows_per_tick, double bytes_per_row) {
    return static_cast<std::size_t>(
        std::min(ticks * rows_per_tick * bytes_per_row, static_cast<double>(kMaxReservedBytes)));
  };
  if (trajectories_) trajectory_rows_.reserve(room(layout.BodyCount(), kTypicalTrajectoryRowBytes));
  if (decisions_) decision_rows_.reserve(room(layout.robot_count, kTypicalDecisionRowBytes));
}

void RunRecorder::Record(const cf::WorldSnapshot& snapshot) {
  if (snapshot.tick == 0) {
    EndEpisode();
    accumulator_.Reset(snapshot.episode);
    accumulator_episode_ = snapshot.episode;
    episode_open_ = true;
  } else if (!episode_open_ || snapshot.tick != last_tick_ + 1) {
    throw std::invalid_argument("RunRecorder::Record: snapshot ticks must be consecutive from 0");
  }
  last_tick_ = snapshot.tick;
  accumulator_.Add(snapshot);
  if (trajectories_) {
    for (const cf::BodyState& b : snapshot.bodies) {
      AppendTrajectoryRow(&trajectory_rows_, snapshot, b);
      trajectory_rows_.push_back('\n');
    }
  }
  if (snapshot.end != cf::EpisodeEnd::kNone) Close();
}

void RunRecorder::RecordCommands(std::span<const cf::Command> commands) {
  if (!decisions_) return;
  if (!episode_open_) throw std::invalid_argument("RunRecorder::RecordCommands: no open episode");
  for (const cf::Command& c : commands) {
    if (c.tick != last_tick_) {
      throw std::invalid_argument("RunRecorder::RecordCommands: command for tick " +
                                  std::to_string(c.tick) + ", snapshot tick is " +
                                  std::to_string(last_tick_));
    }
    AppendDecisionRow(&decision_rows_, accumulator_episode_, c);
    decision_rows_.push_back('\n');
  }
}

void RunRecorder::EndEpisode() {
  if (episode_open_) Close();
}

// Trajectory and decision rows first, then the episode row: the episode row commits the episode
// (result_files.hpp). A write that fails undoes the episode's rows in every file, so no file
// holds rows of an episode that episodes.csv lacks, and the episode is not counted.
void RunRecorder::Close() {
  episode_open_ = false;
  const cf::EpisodeResult result = accumulator_.Result();
  const std::uint64_t trajectories_mark = trajectories_ ? trajectories_->Size() : 0;
  const std::uint64_t decisions_mark = decisions_ ? decisions_->Size() : 0;
  try {
    if (trajectories_) trajectories_->Append(trajectory_rows_);
    if (decisions_) decisions_->Append(decision_rows_);
    if (episodes_) episodes_->Append(EpisodeRow(result) + '\n');
  } catch (const runfiles::WriteError&) {
    trajectory_rows_.clear();
    decision_rows_.clear();
    if (trajectories_) trajectories_->CutTo(trajectories_mark);
    if (decisions_) decisions_->CutTo(decisions_mark);
    throw;
  }
  trajectory_rows_.clear();
  decision_rows_.clear();
  last_ = result;
  metrics_.Add(last_);
}

}  // namespace swarm::world_sim
