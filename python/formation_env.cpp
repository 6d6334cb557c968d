#include "python/formation_env.hpp"

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "core/formation/layout.hpp"
#include "core/formation/learning_setup.hpp"
#include "idl/files/config_loader.hpp"
#include "learner/checkpoint.hpp"
#include "python/array_io.hpp"
#include "python/bindings.hpp"

namespace swarm::python {
namespace cf = core::formation;
namespace fs = std::filesystem;

namespace {

core::config::RunConfig LoadValidConfig(const std::string& path) {
  core::config::RunConfig config = runfiles::LoadRunConfig(path);
  // In process, as `swarm run --transport inproc`: no DDS participant limit.
  const core::config::ConfigIssues issues = core::config::ValidateWithoutParticipantLimit(config);
  if (!issues.empty()) {
    throw std::invalid_argument(path + ": " + core::config::ToString(issues[0]));
  }
  return config;
}

py::dict ToDict(const cf::EpisodeResult& e) {
  py::dict d;
  d["episode"] = e.episode;
  d["end"] = world_sim::EpisodeEndName(e.end);
  d["ticks"] = e.ticks;
  d["time_to_goal_s"] = e.time_to_goal_s;
  d["mean_formation_error_m"] = e.mean_formation_error_m;
  d["final_formation_error_m"] = e.final_formation_error_m;
  d["min_separation_m"] = e.min_separation_m;
  d["collisions"] = e.collisions;
  d["held_commands"] = e.held_commands;
  d["mean_return"] = e.mean_return;
  d["policy_version"] = e.policy_version;
  return d;
}

}  // namespace

FormationEnv::FormationEnv(const std::string& config_path,
                           const std::optional<std::string>& checkpoint,
                           const std::optional<std::string>& record_dir)
    : config_(LoadValidConfig(config_path)),
      policy_kind_(config_.run.policy),
      actions_(config_.scenario.actions),
      observation_(cf::MakeObservationConfig(config_.learning)) {
  if (checkpoint) {
    // As `swarm eval` (orchestrator/run_job.cpp): a run folder stands for its policy checkpoint;
    // the policy kind, filters and network come from the checkpoint.
    const fs::path file = fs::is_directory(*checkpoint) ? learner::PolicyCheckpointPath(*checkpoint)
                                                        : fs::path(*checkpoint);
    learner::PolicyCheckpoint ckpt = learner::ReadPolicyCheckpoint(file);
    const std::optional<core::config::PolicyKind> kind =
        core::config::PolicyKindFromName(ckpt.header.policy);
    if (!kind) {
      throw std::invalid_argument(file.string() + ": unknown policy '" + ckpt.header.policy + "'");
    }
    config_.run.policy = *kind;
    learner::AdoptEvalCheckpoint(ckpt, file, &config_);
    frozen_models_ = std::move(ckpt.models);
    policy_kind_ = config_.run.policy;
    actions_ = cf::ActionSet(config_.scenario.actions);
    observation_ = cf::MakeObservationConfig(config_.learning);
  } else if (core::config::IsLearned(policy_kind_)) {
    // A learned policy without a checkpoint would train with nobody to train it.
    policy_kind_ = core::config::PolicyKind::kConsensus;
  }
  if (record_dir) {
    fs::create_directories(*record_dir);
    files_.emplace();
    files_->trajectories = fs::path(*record_dir) / "trajectories.csv";
    files_->episodes = fs::path(*record_dir) / "episodes.csv";
    if (!frozen_models_.empty()) files_->decisions = fs::path(*record_dir) / "decisions.csv";
  }
  recorder_.emplace(config_.scenario, files_.value_or(world_sim::RecorderFiles{}));
  Build(config_.run.seed);
}

void FormationEnv::Build(std::uint64_t seed) {
  seed_ = seed;
  world_.emplace(config_.scenario, seed);
  const int n = world_->Layout().robot_count;
  const bool frozen = !frozen_models_.empty();
  agents_.clear();
  agents_.reserve(static_cast<std::size_t>(n));
  names_.clear();
  const auto layout = std::make_shared<const cf::ScenarioLayout>(cf::BuildLayout(config_.scenario));
  for (int i = 0; i < n; ++i) {
    agents_.emplace_back(config_.scenario, layout, i,
                         robot_agent::MakePolicy(policy_kind_, config_, frozen), seed);
    names_.push_back("robot_" + std::to_string(i));
    if (frozen) {
      agents_.back().Learned()->Install(
          frozen_models_[static_cast<std::size_t>(cf::ModelOf(config_.learning, i))]);
    }
  }
  states_.resize(static_cast<std::size_t>(n));
  commands_.resize(static_cast<std::size_t>(n));
  episode_ = -1;
}

py::tuple FormationEnv::Reset(std::optional<std::uint64_t> seed, std::optional<int> episode) {
  if (episode && *episode < 0) throw std::invalid_argument("reset: episode must be >= 0");
  if (seed) Build(*seed);
  episode_ = episode ? *episode : episode_ + 1;
  world_->ResetEpisode(episode_);
  recorder_->Record(Snapshot());
  py::dict infos;
  for (const std::string& name : names_) infos[py::str(name)] = py::dict();
  return py::make_tuple(Observations(), infos);
}

void FormationEnv::Inbox(int robot) {
  inbox_.clear();
  for (int j : agents_[static_cast<std::size_t>(robot)].InNeighbours()) {
    inbox_.push_back(states_[static_cast<std::size_t>(j)]);
  }
}

py::dict FormationEnv::Observations() {
  const cf::WorldSnapshot& s = Snapshot();
  const int n = NumRobots();
  for (int i = 0; i < n; ++i) states_[i] = robot_agent::AgentStateFromSnapshot(s, i);
  py::dict out;
  for (int i = 0; i < n; ++i) {
    Inbox(i);
    const core::control::UnicycleCommand u = agents_[i].ConsensusCommand(s, inbox_);
    cf::BuildObservation(observation_, world_->Layout(), config_.scenario.unicycle.v_max_mps, s, i,
                         u, &obs_);
    out[py::str(names_[i])] = ToNumpy(obs_);
  }
  return out;
}

robot_agent::PolicyDecision FormationEnv::DecisionFrom(int robot, const py::handle& action) const {
  const std::string what = names_[static_cast<std::size_t>(robot)] + "'s action";
  robot_agent::PolicyDecision d;
  if (IsInteger(action)) {
    const long long index = IntegerFrom(action, what);
    if (index < 0 || index >= actions_.Size()) {
      throw std::invalid_argument(what + ": index " + std::to_string(index) +
                                  " is outside the action set [0, " +
                                  std::to_string(actions_.Size()) + ")");
    }
    d.correction = actions_.Correction(static_cast<int>(index));
    d.action_index = static_cast<int>(index);
    return d;
  }
  const Eigen::VectorXd raw = VectorFrom(action, 2, what + " (a raw correction [dv, dpsi])");
  d.correction = {raw(0), raw(1)};
  return d;
}

py::tuple FormationEnv::Step(const py::handle& actions) {
  if (episode_ < 0 || world_->EpisodeDone()) {
    throw std::logic_error("FormationEnv.step: the episode has ended (or not started); call "
                           "reset() first");
  }
  const int n = NumRobots();
  // Every action is checked before anything moves: a bad one leaves the env as it was.
  std::vector<std::optional<robot_agent::PolicyDecision>> chosen(static_cast<std::size_t>(n));
  if (!actions.is_none()) {
    if (!py::isinstance<py::dict>(actions)) {
      throw std::invalid_argument("FormationEnv.step: actions must be a dict {agent: action} or "
                                  "None, got " +
                                  std::string(py::str(py::type::handle_of(actions).attr("__name__"))));
    }
    const py::dict given = py::reinterpret_borrow<py::dict>(actions);
    for (const auto& [key, value] : given) {
      const std::string name = py::str(key);
      bool known = false;
      for (const std::string& a : names_) known = known || a == name;
      if (!known) throw std::invalid_argument("FormationEnv.step: unknown agent '" + name + "'");
    }
    for (int i = 0; i < n; ++i) {
      const py::str key(names_[i]);
      if (!given.contains(key)) {
        throw std::invalid_argument("FormationEnv.step: no action for " + names_[i] +
                                    " (give None to let the run's policy decide)");
      }
      const py::handle value = given[key];
      if (!value.is_none()) chosen[i] = DecisionFrom(i, value);
    }
  }
  const cf::WorldSnapshot& before = Snapshot();
  for (int i = 0; i < n; ++i) states_[i] = robot_agent::AgentStateFromSnapshot(before, i);
  for (int i = 0; i < n; ++i) {
    Inbox(i);
    commands_[i] = chosen[i] ? agents_[i].ActWithDecision(before, inbox_, *chosen[i])
                             : agents_[i].Act(before, inbox_);
  }
  recorder_->RecordCommands(commands_);
  world_->Step(commands_);
  const cf::WorldSnapshot& after = Snapshot();
  recorder_->Record(after);
  if (world_->EpisodeDone()) {
    for (robot_agent::RobotAgent& a : agents_) a.EndEpisode(after);
  }

  const bool terminated =
      after.end == cf::EpisodeEnd::kSuccess || after.end == cf::EpisodeEnd::kCollision;
  const bool truncated = after.end == cf::EpisodeEnd::kTimeout;
  py::dict rewards, terminations, truncations, infos;
  for (int i = 0; i < n; ++i) {
    const py::str key(names_[i]);
    const cf::RobotStatus& r = after.robots[i];
    rewards[key] = r.reward;
    terminations[key] = terminated;
    truncations[key] = truncated;
    py::dict info;
    info["action_index"] = commands_[i].action_index;
    info["speed_mps"] = commands_[i].speed_mps;
    info["heading_change_rad"] = commands_[i].heading_change_rad;
    info["at_goal"] = r.at_goal;
    info["collided"] = r.collided;
    info["done"] = r.done;
    infos[key] = info;
  }
  return py::make_tuple(Observations(), rewards, terminations, truncations, infos);
}

py::list FormationEnv::Agents() const {
  py::list out;
  if (episode_ < 0 || world_->EpisodeDone()) return out;
  for (const std::string& a : names_) out.append(a);
  return out;
}

py::list FormationEnv::PossibleAgents() const {
  py::list out;
  for (const std::string& a : names_) out.append(a);
  return out;
}

int FormationEnv::ObservationSize() const { return cf::ObservationSize(observation_); }

py::object FormationEnv::Corrections() const {
  Eigen::MatrixXd c(actions_.Size(), 2);
  for (int a = 0; a < actions_.Size(); ++a) {
    const core::control::UnicycleCommand u = actions_.Correction(a);
    c(a, 0) = u.v_mps;
    c(a, 1) = u.dpsi_rad;
  }
  return MatrixToNumpy(c);
}

py::dict FormationEnv::State() const {
  const cf::WorldSnapshot& s = Snapshot();
  Eigen::MatrixXd bodies(static_cast<Eigen::Index>(s.bodies.size()), 6);
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const cf::BodyState& b = s.bodies[i];
    bodies.row(static_cast<Eigen::Index>(i)) << b.p_m.x(), b.p_m.y(), b.v_mps.x(), b.v_mps.y(),
        b.heading_rad, b.radius_m;
  }
  py::dict d;
  d["episode"] = s.episode;
  d["tick"] = s.tick;
  d["end"] = world_sim::EpisodeEndName(s.end);
  d["bodies"] = MatrixToNumpy(bodies);
  d["robot_count"] = NumRobots();
  return d;
}

py::dict FormationEnv::Metrics() const {
  const cf::RunMetrics m = recorder_->Metrics();
  py::dict d;
  d["episodes"] = m.episodes;
  d["success_rate"] = m.success_rate;
  d["collision_rate"] = m.collision_rate;
  d["timeout_rate"] = m.timeout_rate;
  d["mean_time_to_goal_s"] = m.mean_time_to_goal_s;
  d["mean_formation_error_m"] = m.mean_formation_error_m;
  d["min_separation_m"] = m.min_separation_m;
  d["ticks"] = m.ticks;
  d["held_commands"] = m.held_commands;
  d["mean_return"] = m.mean_return;
  return d;
}

py::dict FormationEnv::LastEpisode() const {
  if (recorder_->EpisodesClosed() == 0) throw std::logic_error("no episode has ended yet");
  return ToDict(recorder_->LastEpisode());
}

std::string FormationEnv::PolicyName() const {
  return std::string(core::config::PolicyKindName(policy_kind_));
}

void BindFormationEnv(py::module_& m) {
  py::class_<FormationEnv>(m, "FormationEnv",
                           "The formation task, PettingZoo Parallel API shape (python/formation_env.hpp)")
      .def(py::init<const std::string&, const std::optional<std::string>&,
                    const std::optional<std::string>&>(),
           py::arg("config"), py::arg("checkpoint") = py::none(), py::arg("record") = py::none())
      .def("reset", &FormationEnv::Reset, py::arg("seed") = py::none(),
           py::arg("episode") = py::none())
      .def("step", &FormationEnv::Step, py::arg("actions"))
      .def_property_readonly("agents", &FormationEnv::Agents)
      .def_property_readonly("possible_agents", &FormationEnv::PossibleAgents)
      .def_property_readonly("num_robots", &FormationEnv::NumRobots)
      .def_property_readonly("observation_size", &FormationEnv::ObservationSize)
      .def_property_readonly("num_actions", &FormationEnv::NumActions)
      .def_property_readonly("corrections", &FormationEnv::Corrections)
      .def_property_readonly("policy", &FormationEnv::PolicyName)
      .def_property_readonly("seed", &FormationEnv::Seed)
      .def_property_readonly("max_steps",
                             [](const FormationEnv& e) { return e.Config().scenario.max_steps; })
      .def_property_readonly("dt_s", [](const FormationEnv& e) { return e.Config().scenario.dt_s; })
      .def("state", &FormationEnv::State)
      .def("metrics", &FormationEnv::Metrics)
      .def("last_episode", &FormationEnv::LastEpisode);
}

}  // namespace swarm::python
