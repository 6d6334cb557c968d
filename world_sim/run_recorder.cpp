#include "world_sim/run_recorder.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "core/formation/layout.hpp"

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

void WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw std::runtime_error("cannot open " + path.string() + " for writing");
  file.write(text.data(), static_cast<std::streamsize>(text.size()));
  file.close();
  if (!file) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

std::string TrajectoryRow(const cf::WorldSnapshot& snapshot, const cf::BodyState& body) {
  char head[96];
  std::snprintf(head, sizeof head, "%d,%d,%d,%s", snapshot.episode, snapshot.tick, body.id,
                body.kind == cf::BodyKind::kRobot ? "robot" : "obstacle");
  std::string row = head;
  for (double x : {body.p_m.x(), body.p_m.y(), body.v_mps.x(), body.v_mps.y(), body.heading_rad}) {
    row.push_back(',');
    AppendNumber(&row, x);
  }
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

RunRecorder::RunRecorder(const core::config::ScenarioConfig& scenario, bool record_trajectories)
    : record_trajectories_(record_trajectories),
      accumulator_(cf::BuildLayout(scenario), scenario.dt_s) {}

void RunRecorder::Record(const cf::WorldSnapshot& snapshot) {
  if (snapshot.tick == 0) {
    EndEpisode();
    accumulator_.Reset(snapshot.episode);
    episode_open_ = true;
  } else if (!episode_open_ || snapshot.tick != last_tick_ + 1) {
    throw std::invalid_argument("RunRecorder::Record: snapshot ticks must be consecutive from 0");
  }
  last_tick_ = snapshot.tick;
  accumulator_.Add(snapshot);
  if (record_trajectories_) {
    for (const cf::BodyState& b : snapshot.bodies) {
      trajectory_text_ += TrajectoryRow(snapshot, b);
      trajectory_text_ += '\n';
    }
  }
  if (snapshot.end != cf::EpisodeEnd::kNone) {
    episodes_.push_back(accumulator_.Result());
    episode_open_ = false;
  }
}

void RunRecorder::EndEpisode() {
  if (!episode_open_) return;
  episodes_.push_back(accumulator_.Result());
  episode_open_ = false;
}

cf::RunMetrics RunRecorder::Metrics() const { return cf::Aggregate(episodes_); }

void RunRecorder::WriteTrajectoriesCsv(const std::filesystem::path& path) const {
  std::string text = kTrajectoriesHeader;
  text += '\n';
  text += trajectory_text_;
  WriteFile(path, text);
}

void RunRecorder::WriteEpisodesCsv(const std::filesystem::path& path) const {
  std::string text = kEpisodesHeader;
  text += '\n';
  for (const cf::EpisodeResult& e : episodes_) {
    char head[64];
    std::snprintf(head, sizeof head, "%d,%s,%d", e.episode, EpisodeEndName(e.end), e.ticks);
    text += head;
    for (double x : {e.time_to_goal_s, e.mean_formation_error_m, e.final_formation_error_m,
                     e.min_separation_m}) {
      text += ',';
      AppendNumber(&text, x);
    }
    char counts[64];
    std::snprintf(counts, sizeof counts, ",%d,%u,", e.collisions, e.held_commands);
    text += counts;
    AppendNumber(&text, e.mean_return);
    text += '\n';
  }
  WriteFile(path, text);
}

}  // namespace swarm::world_sim
