#include "world_sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/control/unicycle.hpp"
#include "core/formation/reward.hpp"
#include "world_sim/collision_world.hpp"

namespace swarm::world_sim {

namespace cf = core::formation;
namespace cc = core::control;

namespace {

std::vector<CollisionBody> Bodies(const cf::ScenarioLayout& layout,
                                  const core::config::ScenarioConfig& scenario) {
  std::vector<CollisionBody> bodies;
  for (const cf::RobotLayout& r : layout.robots) bodies.push_back({r.radius_m, true});
  for (int k = 0; k < layout.obstacle_count; ++k) {
    bodies.push_back({scenario.obstacles.radius_m, false});
  }
  return bodies;
}

}  // namespace

World::World(const core::config::ScenarioConfig& scenario, std::uint64_t seed, std::uint64_t run_id)
    : scenario_(scenario), layout_(cf::BuildLayout(scenario)), seed_(seed) {
  collision_ =
      std::make_unique<CollisionWorld>(Bodies(layout_, scenario_), scenario_.arena,
                                       scenario_.static_boxes, scenario_.near_miss_margin_m);
  snapshot_.run_id = run_id;
  ResetEpisode(0);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::ResetEpisode(int episode) {
  if (episode < 0) throw std::invalid_argument("World::ResetEpisode: episode must be >= 0");
  plan_ = cf::GenerateEpisode(scenario_, seed_, episode);
  const int n = layout_.robot_count;
  snapshot_.episode = episode;
  snapshot_.tick = 0;
  snapshot_.end = cf::EpisodeEnd::kNone;
  snapshot_.held_commands = 0;
  snapshot_.policy_version = 0;
  commanded_ = false;
  snapshot_.bodies.assign(layout_.BodyCount(), cf::BodyState{});
  snapshot_.robots.assign(n, cf::RobotStatus{});
  for (int i = 0; i < n; ++i) {
    cf::BodyState& b = snapshot_.bodies[i];
    b.id = i;
    b.kind = cf::BodyKind::kRobot;
    b.p_m = plan_.robots[i].p_m;
    b.v_mps.setZero();
    b.heading_rad = cc::WrapAngle(plan_.robots[i].heading_rad);
    b.radius_m = layout_.robots[i].radius_m;
    snapshot_.robots[i].id = i;
  }
  for (int k = 0; k < layout_.obstacle_count; ++k) {
    cf::BodyState& b = snapshot_.bodies[n + k];
    b.id = n + k;
    b.kind = cf::BodyKind::kObstacle;
    b.radius_m = plan_.obstacles[k].radius_m;
  }
  // Obstacles drive straight, so they always face along their path.
  obstacle_headings_.clear();
  for (const cf::ObstaclePlan& o : plan_.obstacles) {
    const Eigen::Vector2d path = o.goal_m - o.start_m;
    obstacle_headings_.push_back(std::atan2(path.y(), path.x()));
  }
  last_commands_.assign(n, cf::Command{});
  for (int i = 0; i < n; ++i) last_commands_[i].robot_id = i;
  arrived_.assign(n, false);
  near_misses_episode_ = 0;
  UpdateStatus(true);
}

StepReport World::Step(std::span<const cf::Command> commands) {
  if (EpisodeDone()) throw std::logic_error("World::Step: the episode has ended; reset first");
  const int n = layout_.robot_count;
  const int k = snapshot_.tick;
  seen_.assign(static_cast<std::size_t>(n), false);
  fresh_.assign(static_cast<std::size_t>(n), false);
  for (const cf::Command& c : commands) {
    if (c.robot_id < 0 || c.robot_id >= n) {
      throw std::invalid_argument("World::Step: command for unknown robot " +
                                  std::to_string(c.robot_id));
    }
    if (seen_[c.robot_id]) {
      throw std::invalid_argument("World::Step: two commands for robot " +
                                  std::to_string(c.robot_id));
    }
    seen_[c.robot_id] = true;
    if (c.tick != k) continue;  // stale or early: treated as missing
    last_commands_[c.robot_id] = c;
    fresh_[c.robot_id] = true;
    snapshot_.policy_version = commanded_ ? std::min(snapshot_.policy_version, c.policy_version)
                                          : c.policy_version;
    commanded_ = true;
  }
  StepReport report;
  for (int i = 0; i < n; ++i) {
    snapshot_.robots[i].held = !fresh_[i];
    if (!fresh_[i]) {
      ++report.held_commands;
      report.held_robot_ids.push_back(i);
      last_commands_[i].speed_mps *= kSafeHoldSpeedFactor;
      last_commands_[i].heading_change_rad = 0.0;
    }
    cf::BodyState& b = snapshot_.bodies[i];
    const cc::UnicycleCommand u = cc::Clamp(
        scenario_.unicycle, {last_commands_[i].speed_mps, last_commands_[i].heading_change_rad});
    cc::UnicycleState s{b.p_m, b.heading_rad};
    cc::StepUnicycle(scenario_.unicycle, u, scenario_.dt_s, &s);  // Eq. 15
    b.p_m = s.p_m;
    b.heading_rad = s.psi_rad;
    b.v_mps = cc::HeadingVelocity(s.psi_rad, u.v_mps);
  }
  snapshot_.held_commands += static_cast<std::uint32_t>(report.held_commands);
  held_total_ += static_cast<std::uint64_t>(report.held_commands);
  snapshot_.tick = k + 1;
  UpdateStatus(false);
  for (const cf::RobotStatus& r : snapshot_.robots) report.collided_robots += r.collided ? 1 : 0;
  report.near_misses = last_near_misses_;
  return report;
}

void World::UpdateStatus(bool first_tick) {
  const int n = layout_.robot_count;
  const double t = snapshot_.tick * scenario_.dt_s;
  for (int k = 0; k < layout_.obstacle_count; ++k) {
    cf::BodyState& b = snapshot_.bodies[n + k];
    cf::ObstacleAt(plan_.obstacles[k], t, &b.p_m, &b.v_mps);
    b.heading_rad = obstacle_headings_[static_cast<std::size_t>(k)];
  }
  positions_.resize(snapshot_.bodies.size());
  for (std::size_t i = 0; i < positions_.size(); ++i) positions_[i] = snapshot_.bodies[i].p_m;
  collision_->SetPositions(positions_);
  const ContactReport& contacts = collision_->Query();
  last_near_misses_ = contacts.near_misses;
  near_misses_episode_ += static_cast<std::uint64_t>(contacts.near_misses);

  bool any_collision = false;
  bool all_at_goal = true;
  for (int i = 0; i < n; ++i) {
    cf::RobotStatus& r = snapshot_.robots[i];
    r.collided = contacts.collided[i];
    r.at_goal =
        (snapshot_.bodies[i].p_m - layout_.robots[i].goal_m).norm() <= scenario_.goal_tolerance_m;
    const bool arrived_now = r.at_goal && !arrived_[i];
    // Eq. 16; tick 0 is a reset, not the result of a step.
    r.reward =
        first_tick ? 0.0 : cf::StepReward(scenario_.reward, r.collided, arrived_now, arrived_[i]);
    arrived_[i] = arrived_[i] || r.at_goal;
    any_collision = any_collision || r.collided;
    all_at_goal = all_at_goal && r.at_goal;
  }
  if (any_collision) {
    snapshot_.end = cf::EpisodeEnd::kCollision;
  } else if (all_at_goal) {
    snapshot_.end = cf::EpisodeEnd::kSuccess;
  } else if (snapshot_.tick >= scenario_.max_steps) {
    snapshot_.end = cf::EpisodeEnd::kTimeout;
  }
  const bool ended = snapshot_.end != cf::EpisodeEnd::kNone;
  for (int i = 0; i < n; ++i) snapshot_.robots[i].done = arrived_[i] || ended;
}

}  // namespace swarm::world_sim
