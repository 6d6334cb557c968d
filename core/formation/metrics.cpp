#include "core/formation/metrics.hpp"

#include <algorithm>
#include <limits>

#include "core/formation/reward.hpp"

namespace swarm::core::formation {

double FormationError(const ScenarioLayout& layout, const WorldSnapshot& snapshot) {
  double sum = 0.0;
  int edges = 0;
  for (const RobotLayout& r : layout.robots) {
    const Eigen::Vector2d& p_i = snapshot.bodies[r.id].p_m;
    for (const InNeighbour& n : r.in_neighbours) {
      sum += ((p_i - snapshot.bodies[n.robot_id].p_m) - n.d_m).norm();
      ++edges;
    }
  }
  return edges > 0 ? sum / edges : 0.0;
}

double MinSeparation(const WorldSnapshot& snapshot) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = snapshot.bodies.size();
  for (std::size_t i = 0; i < n; ++i) {
    const BodyState& a = snapshot.bodies[i];
    if (a.kind != BodyKind::kRobot) continue;
    for (std::size_t j = 0; j < n; ++j) {
      const BodyState& b = snapshot.bodies[j];
      // Each robot-robot pair once; every robot-obstacle pair.
      if (j == i || (b.kind == BodyKind::kRobot && j < i)) continue;
      best = std::min(best, DiscClearance(a.p_m, a.radius_m, b.p_m, b.radius_m));
    }
  }
  return best;
}

void MetricsAccumulator::Add(const EpisodeResult& e) {
  if (episodes_ == 0) min_separation_m_ = std::numeric_limits<double>::infinity();
  ++episodes_;
  if (e.end == EpisodeEnd::kSuccess) {
    ++success_;
    time_to_goal_s_ += e.time_to_goal_s;
  }
  if (e.end == EpisodeEnd::kCollision) ++collision_;
  if (e.end == EpisodeEnd::kTimeout) ++timeout_;
  formation_error_m_ += e.mean_formation_error_m;
  return_ += e.mean_return;
  min_separation_m_ = std::min(min_separation_m_, e.min_separation_m);
  ticks_ += e.ticks;
  held_commands_ += e.held_commands;
}

RunMetrics MetricsAccumulator::Result() const {
  RunMetrics m;
  m.episodes = episodes_;
  m.mean_time_to_goal_s = std::numeric_limits<double>::quiet_NaN();
  if (episodes_ == 0) return m;
  const double n = static_cast<double>(episodes_);
  m.success_rate = success_ / n;
  m.collision_rate = collision_ / n;
  m.timeout_rate = timeout_ / n;
  if (success_ > 0) m.mean_time_to_goal_s = time_to_goal_s_ / success_;
  m.mean_formation_error_m = formation_error_m_ / n;
  m.mean_return = return_ / n;
  m.min_separation_m = min_separation_m_;
  m.ticks = ticks_;
  m.held_commands = held_commands_;
  return m;
}

RunMetrics Aggregate(std::span<const EpisodeResult> episodes) {
  MetricsAccumulator acc;
  for (const EpisodeResult& e : episodes) acc.Add(e);
  return acc.Result();
}

EpisodeAccumulator::EpisodeAccumulator(const ScenarioLayout& layout, double dt_s)
    : layout_(layout), dt_s_(dt_s) {
  Reset(0);
}

void EpisodeAccumulator::Reset(int episode) {
  result_ = EpisodeResult{};
  result_.episode = episode;
  result_.min_separation_m = std::numeric_limits<double>::infinity();
  formation_error_sum_m_ = 0.0;
  snapshots_ = 0;
  returns_.assign(layout_.robot_count, 0.0);
}

void EpisodeAccumulator::Add(const WorldSnapshot& snapshot) {
  const double error = FormationError(layout_, snapshot);
  formation_error_sum_m_ += error;
  ++snapshots_;
  result_.mean_formation_error_m = formation_error_sum_m_ / snapshots_;
  result_.final_formation_error_m = error;
  result_.min_separation_m =
      std::min(result_.min_separation_m, separation_.MinSeparation(snapshot));
  result_.ticks = snapshot.tick;
  result_.held_commands = snapshot.held_commands;
  result_.policy_version = snapshot.policy_version;
  result_.end = snapshot.end;
  result_.collisions = 0;
  double ret = 0.0;
  for (const RobotStatus& r : snapshot.robots) {
    returns_[r.id] += r.reward;
    ret += returns_[r.id];
    if (r.collided) ++result_.collisions;
  }
  result_.mean_return = layout_.robot_count > 0 ? ret / layout_.robot_count : 0.0;
  result_.time_to_goal_s = snapshot.end == EpisodeEnd::kSuccess ? snapshot.tick * dt_s_ : 0.0;
}

EpisodeResult EpisodeAccumulator::Result() const { return result_; }

}  // namespace swarm::core::formation
