#include "idl/formation_convert.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <string>

#include "core/formation/world_shard.hpp"

namespace swarm::wire {

namespace cf = core::formation;
using runfiles::DropReason;

static_assert(std::size(swarm_wire_CommandBatch{}.dropped_by_reason) ==
                  runfiles::kDropReasonCount,
              "swarm.idl's CommandBatch.dropped_by_reason has one count per DropReason");

namespace {

bool Finite(std::initializer_list<double> values) {
  for (double x : values) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

swarm_wire_BodyState BodyToWire(const cf::BodyState& b) {
  return swarm_wire_BodyState{static_cast<uint32_t>(b.id),
                              static_cast<uint8_t>(b.kind),
                              b.p_m.x(),
                              b.p_m.y(),
                              b.v_mps.x(),
                              b.v_mps.y(),
                              b.heading_rad,
                              b.radius_m};
}

swarm_wire_RobotOutcome RobotToWire(const cf::RobotStatus& r) {
  return swarm_wire_RobotOutcome{
      static_cast<uint32_t>(r.id), r.reward, r.done, r.collided, r.at_goal, r.held};
}

cf::BodyState BodyFromWire(const swarm_wire_BodyState& b) {
  cf::BodyState out;
  out.id = static_cast<int>(b.id);
  out.kind = static_cast<cf::BodyKind>(b.kind);
  out.p_m = Eigen::Vector2d(b.px, b.py);
  out.v_mps = Eigen::Vector2d(b.vx, b.vy);
  out.heading_rad = b.heading;
  out.radius_m = b.radius;
  return out;
}

cf::RobotStatus RobotFromWire(const swarm_wire_RobotOutcome& r) {
  return cf::RobotStatus{
      static_cast<int>(r.robot_id), r.reward, r.done, r.collided, r.at_goal, r.held};
}

// The checks of a world_state sample (FromWire, FromWireShard): body k must have id
// body_id(k) and robot outcome k id robot_id(k), after the counts were checked.
template <typename BodyId, typename RobotId>
std::optional<Rejection> CheckWorldState(const swarm_wire_WorldState& msg, const RunShape& shape,
                                         BodyId body_id, RobotId robot_id) {
  const bool tick = msg.phase == swarm_wire_kPhaseTick;
  if ((!tick && msg.phase != swarm_wire_kPhaseRunEnd) ||
      msg.end > static_cast<std::uint8_t>(cf::EpisodeEnd::kTimeout) || msg.tick < 0 ||
      msg.episode < 0 || (tick && msg.episode >= shape.episodes)) {
    return Rejection{DropReason::kRange, "phase, episode end, episode " +
                                             std::to_string(msg.episode) + " or tick " +
                                             std::to_string(msg.tick) + " out of range"};
  }
  for (std::uint32_t i = 0; i < msg.bodies._length; ++i) {
    const swarm_wire_BodyState& b = msg.bodies._buffer[i];
    if (b.id != body_id(i)) {
      return Rejection{DropReason::kRange, "body " + std::to_string(body_id(i)) +
                                               " has another id (" + std::to_string(b.id) + ")"};
    }
    if (!Finite({b.px, b.py, b.vx, b.vy, b.heading, b.radius})) {
      return Rejection{DropReason::kNonFinite, "non-finite state of body " + std::to_string(b.id)};
    }
  }
  for (std::uint32_t i = 0; i < msg.robots._length; ++i) {
    const swarm_wire_RobotOutcome& r = msg.robots._buffer[i];
    if (r.robot_id != robot_id(i)) {
      return Rejection{DropReason::kRange, "robot " + std::to_string(robot_id(i)) +
                                               " has another id (" + std::to_string(r.robot_id) +
                                               ")"};
    }
    if (!std::isfinite(r.reward)) {
      return Rejection{DropReason::kNonFinite,
                       "non-finite reward of robot " + std::to_string(r.robot_id)};
    }
  }
  return std::nullopt;
}

// The header fields of a snapshot carried by `msg`, no bodies or robots yet.
cf::WorldSnapshot SnapshotHeader(const swarm_wire_WorldState& msg) {
  cf::WorldSnapshot s;
  s.run_id = msg.run_id;
  s.episode = msg.episode;
  s.tick = msg.tick;
  s.end = static_cast<cf::EpisodeEnd>(msg.end);
  s.held_commands = msg.held_commands;
  s.policy_version = msg.policy_version;
  return s;
}

Rejection ShapeRejection(const swarm_wire_WorldState& msg, std::size_t bodies, std::size_t robots,
                         const char* whose) {
  return Rejection{DropReason::kShape, std::to_string(msg.bodies._length) + " bodies and " +
                                           std::to_string(msg.robots._length) + " robots, " +
                                           whose + " has " + std::to_string(bodies) + " and " +
                                           std::to_string(robots)};
}

}  // namespace

void WorldStateMessage::FillHeader(const cf::WorldSnapshot& snapshot, std::uint8_t phase) {
  msg_.run_id = snapshot.run_id;
  msg_.episode = snapshot.episode;
  msg_.tick = snapshot.tick;
  msg_.phase = phase;
  msg_.end = static_cast<uint8_t>(snapshot.end);
  msg_.held_commands = snapshot.held_commands;
  msg_.policy_version = snapshot.policy_version;
  // The buffers stay owned here: _release = false tells Cyclone never to free them.
  msg_.bodies = {static_cast<uint32_t>(bodies_.size()), static_cast<uint32_t>(bodies_.size()),
                 bodies_.data(), false};
  msg_.robots = {static_cast<uint32_t>(robots_.size()), static_cast<uint32_t>(robots_.size()),
                 robots_.data(), false};
}

void WorldStateMessage::Fill(const cf::WorldSnapshot& snapshot, std::uint8_t phase) {
  bodies_.resize(snapshot.bodies.size());
  for (std::size_t i = 0; i < snapshot.bodies.size(); ++i) {
    bodies_[i] = BodyToWire(snapshot.bodies[i]);
  }
  robots_.resize(snapshot.robots.size());
  for (std::size_t i = 0; i < snapshot.robots.size(); ++i) {
    robots_[i] = RobotToWire(snapshot.robots[i]);
  }
  FillHeader(snapshot, phase);
}

void WorldStateMessage::FillShard(const cf::WorldSnapshot& snapshot, std::uint8_t phase,
                                  std::span<const int> shard) {
  bodies_.clear();
  robots_.clear();
  for (int id : shard) {
    const auto u = static_cast<std::size_t>(id);
    bodies_.push_back(BodyToWire(snapshot.bodies.at(u)));
    if (u < snapshot.robots.size()) robots_.push_back(RobotToWire(snapshot.robots[u]));
  }
  FillHeader(snapshot, phase);
}

void WorldStateMessage::MarkHeld(int robot_id) {
  // Outcomes are in ascending robot id order (the whole list, or a shard's).
  const auto at = std::lower_bound(
      robots_.begin(), robots_.end(), robot_id,
      [](const swarm_wire_RobotOutcome& r, int id) { return static_cast<int>(r.robot_id) < id; });
  if (at != robots_.end() && static_cast<int>(at->robot_id) == robot_id) at->held = true;
}

Checked<cf::WorldSnapshot> FromWire(const swarm_wire_WorldState& msg, const RunShape& shape) {
  if (msg.bodies._length != static_cast<std::uint32_t>(shape.bodies) ||
      msg.robots._length != static_cast<std::uint32_t>(shape.robots)) {
    return ShapeRejection(msg, static_cast<std::size_t>(shape.bodies),
                          static_cast<std::size_t>(shape.robots), "the run");
  }
  const auto same = [](std::uint32_t i) { return i; };
  if (std::optional<Rejection> r = CheckWorldState(msg, shape, same, same)) return *r;
  cf::WorldSnapshot s = SnapshotHeader(msg);
  s.bodies.resize(msg.bodies._length);
  for (uint32_t i = 0; i < msg.bodies._length; ++i) {
    s.bodies[i] = BodyFromWire(msg.bodies._buffer[i]);
  }
  s.robots.resize(msg.robots._length);
  for (uint32_t i = 0; i < msg.robots._length; ++i) {
    s.robots[i] = RobotFromWire(msg.robots._buffer[i]);
  }
  return s;
}

Checked<cf::WorldSnapshot> FromWireShard(const swarm_wire_WorldState& msg, const RunShape& shape,
                                         const cf::ScenarioLayout& layout,
                                         std::span<const int> shard) {
  // The shard's robots are its ids below the robot count (ascending, so a prefix).
  const auto robots = static_cast<std::size_t>(
      std::lower_bound(shard.begin(), shard.end(), shape.robots) - shard.begin());
  if (msg.bodies._length != shard.size() || msg.robots._length != robots) {
    return ShapeRejection(msg, shard.size(), robots, "this process's shard");
  }
  const auto body_id = [&](std::uint32_t i) { return static_cast<std::uint32_t>(shard[i]); };
  if (std::optional<Rejection> r = CheckWorldState(msg, shape, body_id, body_id)) return *r;
  cf::WorldSnapshot s = SnapshotHeader(msg);
  s.bodies.reserve(static_cast<std::size_t>(shape.bodies));
  for (int id = 0; id < shape.bodies; ++id) s.bodies.push_back(cf::BodyOutsideShard(layout, id));
  s.robots.reserve(static_cast<std::size_t>(shape.robots));
  for (int id = 0; id < shape.robots; ++id) s.robots.push_back(cf::RobotOutsideShard(id));
  for (uint32_t i = 0; i < msg.bodies._length; ++i) {
    s.bodies[static_cast<std::size_t>(shard[i])] = BodyFromWire(msg.bodies._buffer[i]);
  }
  for (uint32_t i = 0; i < msg.robots._length; ++i) {
    s.robots[static_cast<std::size_t>(shard[i])] = RobotFromWire(msg.robots._buffer[i]);
  }
  return s;
}

swarm_wire_AgentState ToWire(const cf::AgentState& state, std::uint64_t run_id, int episode) {
  return swarm_wire_AgentState{static_cast<uint32_t>(state.robot_id),
                               run_id,
                               episode,
                               state.tick,
                               state.p_m.x(),
                               state.p_m.y(),
                               state.v_mps.x(),
                               state.v_mps.y()};
}

Checked<cf::AgentState> FromWire(const swarm_wire_AgentState& msg, const RunShape& shape) {
  if (msg.robot_id >= static_cast<std::uint32_t>(shape.robots) || msg.episode < 0 ||
      msg.episode >= shape.episodes || msg.tick < 0) {
    return Rejection{DropReason::kRange, "robot " + std::to_string(msg.robot_id) + ", episode " +
                                             std::to_string(msg.episode) + " or tick " +
                                             std::to_string(msg.tick) + " out of range"};
  }
  if (!Finite({msg.px, msg.py, msg.vx, msg.vy})) {
    return Rejection{DropReason::kNonFinite,
                     "non-finite state of robot " + std::to_string(msg.robot_id)};
  }
  cf::AgentState s;
  s.robot_id = static_cast<int>(msg.robot_id);
  s.tick = msg.tick;
  s.p_m = Eigen::Vector2d(msg.px, msg.py);
  s.v_mps = Eigen::Vector2d(msg.vx, msg.vy);
  return s;
}

void CommandBatchMessage::Begin(int first_robot, std::uint64_t run_id, int episode, int tick) {
  commands_.clear();
  msg_.first_robot = static_cast<uint32_t>(first_robot);
  msg_.run_id = run_id;
  msg_.episode = episode;
  msg_.tick = tick;
  SetDrops({});
  Point();
}

void CommandBatchMessage::Add(const cf::Command& command) {
  commands_.push_back(swarm_wire_RobotCommand{static_cast<uint32_t>(command.robot_id),
                                              command.speed_mps,
                                              command.heading_change_rad,
                                              command.action_index,
                                              command.policy_version,
                                              command.missing_neighbours,
                                              command.zeta,
                                              static_cast<int16_t>(command.explored),
                                              command.rho2,
                                              command.noise_variance,
                                              command.ratio,
                                              static_cast<int16_t>(command.epistemic_gate)});
  Point();
}

void CommandBatchMessage::SetDrops(const runfiles::DropCounts& drops) {
  for (std::size_t r = 0; r < runfiles::kDropReasonCount; ++r) {
    msg_.dropped_by_reason[r] = static_cast<std::uint32_t>(drops.by_reason[r]);
  }
  msg_.dropped_samples = static_cast<std::uint32_t>(drops.Total());
}

void CommandBatchMessage::Point() {
  // The buffer stays owned here: _release = false tells Cyclone never to free it.
  msg_.commands = {static_cast<uint32_t>(commands_.size()),
                   static_cast<uint32_t>(commands_.size()), commands_.data(), false};
}

Checked<CommandBatch> FromWire(const swarm_wire_CommandBatch& msg, const RunShape& shape) {
  const auto robots = static_cast<std::uint32_t>(shape.robots);
  if (msg.first_robot >= robots || msg.tick < -1) {
    return Rejection{DropReason::kRange, "batch of first robot " +
                                             std::to_string(msg.first_robot) + " or tick " +
                                             std::to_string(msg.tick) + " out of range"};
  }
  CommandBatch batch;
  batch.first_robot = static_cast<int>(msg.first_robot);
  batch.episode = msg.episode;
  batch.tick = msg.tick;
  for (std::size_t r = 0; r < runfiles::kDropReasonCount; ++r) {
    batch.drops.by_reason[r] = msg.dropped_by_reason[r];
  }
  // Range before finiteness (idl/run_shape.hpp: the first check failed names the reason).
  for (std::uint32_t i = 0; i < msg.commands._length; ++i) {
    const swarm_wire_RobotCommand& m = msg.commands._buffer[i];
    // Ascending ids: none twice, so a batch cannot make a robot count more than once.
    if (m.robot_id >= robots || (i > 0 && m.robot_id <= msg.commands._buffer[i - 1].robot_id)) {
      return Rejection{DropReason::kRange, "robot " + std::to_string(m.robot_id) +
                                               " out of range or not after the robot before it"};
    }
    if (m.epistemic_gate < -1 || m.epistemic_gate > 1) {
      return Rejection{DropReason::kRange, "epistemic_gate " + std::to_string(m.epistemic_gate) +
                                               " of robot " + std::to_string(m.robot_id) +
                                               " is not -1, 0 or 1"};
    }
  }
  batch.commands.reserve(msg.commands._length);
  for (std::uint32_t i = 0; i < msg.commands._length; ++i) {
    const swarm_wire_RobotCommand& m = msg.commands._buffer[i];
    if (!Finite({m.speed, m.heading_change})) {
      return Rejection{DropReason::kNonFinite,
                       "non-finite command of robot " + std::to_string(m.robot_id)};
    }
    cf::Command c;
    c.robot_id = static_cast<int>(m.robot_id);
    c.tick = msg.tick;
    c.speed_mps = m.speed;
    c.heading_change_rad = m.heading_change;
    c.action_index = m.action_index;
    c.policy_version = m.policy_version;
    c.missing_neighbours = m.missing_neighbours;
    c.zeta = m.zeta;
    c.explored = m.explored;
    c.rho2 = m.rho2;
    c.noise_variance = m.noise_variance;
    c.ratio = m.ratio;
    c.epistemic_gate = m.epistemic_gate;
    batch.commands.push_back(c);
  }
  return batch;
}

}  // namespace swarm::wire
