#include "idl/learning_convert.hpp"

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/learning/q_policy_snapshot_fields.hpp"

namespace swarm::wire {

namespace learning = core::learning;

namespace {

// A sequence view of an owned vector (_release = false: Cyclone never frees it).
template <typename Seq, typename T>
Seq View(std::vector<T>& v) {
  return {static_cast<uint32_t>(v.size()), static_cast<uint32_t>(v.size()), v.data(), false};
}

using runfiles::DropReason;

Rejection Refuse(DropReason reason, std::string detail) { return {reason, std::move(detail)}; }

template <typename Seq>
bool AllFinite(const Seq& seq) {
  for (uint32_t i = 0; i < seq._length; ++i) {
    if (!std::isfinite(seq._buffer[i])) return false;
  }
  return true;
}

}  // namespace

void PolicyMessage::Fill(const learning::QPolicySnapshot& s, std::uint32_t model_id,
                         std::uint64_t run_id) {
  snapshot_ = s;
  buffers_ = {};
  msg_ = {};
  msg_.model_id = model_id;
  msg_.run_id = run_id;
  WireWriter<swarm_wire_Policy> writer(msg_, buffers_);
  VisitFields(snapshot_, writer);
}

Checked<learning::QPolicySnapshot> FromWire(const swarm_wire_Policy& m, const RunShape& shape) {
  WireProblems problems;
  if (m.model_id >= static_cast<std::uint32_t>(shape.models)) {
    problems.Add(DropReason::kRange, "model id " + std::to_string(m.model_id) + ", the run has " +
                                         std::to_string(shape.models));
  }
  learning::QPolicySnapshot s;
  WireReader<const swarm_wire_Policy> reader(m, shape, problems);
  VisitFields(s, reader);
  // Between fields, once each is well formed on its own.
  if (!problems.First() && !(s.support.v_min < s.support.v_max)) {
    problems.Add(DropReason::kRange, "support with v_min >= v_max");
  }
  if (std::optional<Rejection> problem = problems.First()) return std::move(*problem);
  // What the checks above cover, the snapshot's own invariants restate; a mismatch between the
  // two would be a bug here, refused rather than thrown below the edge.
  try {
    learning::Validate(s);
  } catch (const std::invalid_argument& e) {
    return Rejection{DropReason::kShape, e.what()};
  }
  return s;
}

dds_sequence_swarm_wire_Transition ExperienceMessage::TransitionBuffers::Fill(
    const std::vector<learning::Transition>& from) {
  const std::size_t n = from.size();
  obs.resize(n);
  next_obs.resize(n);
  transitions.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const learning::Transition& t = from[i];
    obs[i].assign(t.obs.data(), t.obs.data() + t.obs.size());
    next_obs[i].assign(t.next_obs.data(), t.next_obs.data() + t.next_obs.size());
    transitions[i].obs = View<dds_sequence_float>(obs[i]);
    transitions[i].action = t.action;
    transitions[i].reward = t.reward;
    transitions[i].next_obs = View<dds_sequence_float>(next_obs[i]);
    transitions[i].terminal = t.terminal;
  }
  return View<dds_sequence_swarm_wire_Transition>(transitions);
}

void ExperienceMessage::Fill(const core::formation::ExperienceBatch& b, std::uint64_t run_id) {
  msg_.robot_id = static_cast<uint32_t>(b.robot_id);
  msg_.run_id = run_id;
  msg_.episode = b.episode;
  msg_.batch_index = b.sequence;
  msg_.source = b.source;
  msg_.last_of_episode = b.last_of_episode;
  msg_.policy_version = b.policy_version;
  msg_.transitions = transitions_.Fill(b.transitions);
  msg_.counterfactuals = counterfactuals_.Fill(b.counterfactuals);
}

namespace {

// The first problem of a wire sequence of transitions (`kind` names them in the message).
std::optional<Rejection> CheckTransitions(const dds_sequence_swarm_wire_Transition& seq,
                                          const RunShape& shape, const std::string& kind) {
  const auto obs_size = static_cast<std::uint32_t>(shape.observation_size);
  for (uint32_t i = 0; i < seq._length; ++i) {
    const swarm_wire_Transition& w = seq._buffer[i];
    const std::string which = kind + " " + std::to_string(i);
    if (w.obs._length != obs_size || w.next_obs._length != obs_size) {
      return Refuse(DropReason::kShape,
                    which + " has observations of " + std::to_string(w.obs._length) + "/" +
                        std::to_string(w.next_obs._length) + " values, the run's have " +
                        std::to_string(obs_size));
    }
    if (w.action < 0 || w.action >= shape.num_actions) {
      return Refuse(DropReason::kRange, which + " has action " + std::to_string(w.action) +
                                            ", the run has " + std::to_string(shape.num_actions));
    }
    if (!AllFinite(w.obs) || !AllFinite(w.next_obs) || !std::isfinite(w.reward)) {
      return Refuse(DropReason::kNonFinite, "non-finite value in " + which);
    }
  }
  return std::nullopt;
}

std::vector<learning::Transition> Transitions(const dds_sequence_swarm_wire_Transition& seq) {
  std::vector<learning::Transition> out;
  out.reserve(seq._length);
  for (uint32_t i = 0; i < seq._length; ++i) {
    const swarm_wire_Transition& w = seq._buffer[i];
    learning::Transition t;
    t.obs = Eigen::Map<const Eigen::VectorXf>(w.obs._buffer, w.obs._length);
    t.next_obs = Eigen::Map<const Eigen::VectorXf>(w.next_obs._buffer, w.next_obs._length);
    t.action = w.action;
    t.reward = w.reward;
    t.terminal = w.terminal;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

Checked<core::formation::ExperienceBatch> FromWire(const swarm_wire_Experience& m,
                                                   const RunShape& shape) {
  if (m.robot_id >= static_cast<std::uint32_t>(shape.robots) || m.episode < 0 ||
      m.episode >= shape.episodes || m.batch_index < 0) {
    return Refuse(DropReason::kRange, "robot " + std::to_string(m.robot_id) + ", episode " +
                                          std::to_string(m.episode) + ", batch " +
                                          std::to_string(m.batch_index) + " outside the run's " +
                                          std::to_string(shape.robots) + " robots and " +
                                          std::to_string(shape.episodes) + " episodes");
  }
  if (std::optional<Rejection> r = CheckTransitions(m.transitions, shape, "transition")) {
    return std::move(*r);
  }
  if (std::optional<Rejection> r = CheckTransitions(m.counterfactuals, shape, "counterfactual")) {
    return std::move(*r);
  }
  core::formation::ExperienceBatch b;
  b.robot_id = static_cast<int>(m.robot_id);
  b.episode = m.episode;
  b.sequence = m.batch_index;
  b.source = m.source;
  b.last_of_episode = m.last_of_episode;
  b.policy_version = m.policy_version;
  b.transitions = Transitions(m.transitions);
  b.counterfactuals = Transitions(m.counterfactuals);
  return b;
}

}  // namespace swarm::wire
