#include "python/gym_env.hpp"

#include <stdexcept>
#include <type_traits>

#include "core/envs/reward_noise.hpp"
#include "python/array_io.hpp"
#include "python/bindings.hpp"

namespace swarm::python {
namespace ce = core::envs;

namespace {

// Every env but DoorKey counts the time limit itself; DoorKey's count is its state's step_count.
template <typename Env>
void SetEnvState(Env& env, const Eigen::VectorXd& v, std::optional<int> steps) {
  if constexpr (std::is_same_v<Env, ce::DoorKey>) {
    if (steps && *steps != static_cast<int>(v(v.size() - 1))) {
      throw std::invalid_argument("DoorKey: steps must equal the state's step_count");
    }
    env.SetStateVector(v);
  } else {
    if (steps && *steps < 0) throw std::invalid_argument("set_state: steps must be >= 0");
    env.SetStateVector(v, steps.value_or(0));
  }
}

}  // namespace

CoreEnv MakeCoreEnv(const std::string& name) {
  if (std::optional<ce::DiscreteEnv> d = ce::MakeDiscreteEnv(name)) return std::move(*d);
  if (std::optional<ce::ContinuousEnv> c = ce::MakeContinuousEnv(name)) return std::move(*c);
  throw std::invalid_argument("unknown environment '" + name + "'; known: " +
                              std::string(ce::DiscreteEnvNames()) + ", " +
                              std::string(ce::ContinuousEnvNames()));
}

void SetCoreEnvState(CoreEnv& env, const Eigen::VectorXd& state, std::optional<int> steps) {
  std::visit(
      [&](auto& variant) {
        std::visit([&](auto& e) { SetEnvState(e, state, steps); }, variant);
      },
      env);
}

int CoreEnvSteps(const CoreEnv& env) {
  return std::visit([](const auto& variant) {
    return std::visit([](const auto& e) { return e.Steps(); }, variant);
  }, env);
}

GymEnv::GymEnv(const std::string& name, bool reward_noise, double noise_scale)
    : name_(name),
      env_(MakeCoreEnv(name)),
      reward_noise_(reward_noise),
      noise_scale_(noise_scale),
      reset_rng_(core::math::MakeRng(0, {kResetStream})),
      noise_rng_(core::math::MakeRng(0, {kRewardNoiseStream})) {
  if (!(noise_scale >= 0.0)) throw std::invalid_argument("reward_noise_scale must be >= 0");
}

py::tuple GymEnv::Reset(std::optional<std::uint64_t> seed) {
  if (seed) {
    reset_rng_ = core::math::MakeRng(*seed, {kResetStream});
    noise_rng_ = core::math::MakeRng(*seed, {kRewardNoiseStream});
  }
  const Eigen::VectorXf obs = std::visit([&](auto& e) { return ce::Reset(e, reset_rng_); }, env_);
  return py::make_tuple(ToNumpy(obs), py::dict());
}

py::tuple GymEnv::Finish(const ce::EnvStep& step) {
  py::dict info;
  double reward = step.reward;
  if (reward_noise_) {
    reward = ce::NoisyReward(step.reward, noise_scale_, noise_rng_);
    info["raw_reward"] = step.reward;
  }
  return py::make_tuple(ToNumpy(step.observation), reward, step.terminated, step.truncated, info);
}

py::tuple GymEnv::Step(const py::handle& action) {
  if (auto* d = std::get_if<ce::DiscreteEnv>(&env_)) {
    const long long a = IntegerFrom(action, name_ + ": the action");
    const int n = ce::NumActions(*d);
    if (a < 0 || a >= n) {
      throw std::invalid_argument(name_ + ": the action must be in [0, " + std::to_string(n) +
                                  "), got " + std::to_string(a));
    }
    return Finish(ce::Step(*d, static_cast<int>(a)));
  }
  auto& c = std::get<ce::ContinuousEnv>(env_);
  const Eigen::VectorXd a = VectorFrom(action, ce::ActionDim(c), name_ + ": the action");
  return Finish(ce::Step(c, a));
}

py::tuple GymEnv::GetState() const {
  const Eigen::VectorXd v = std::visit([](const auto& e) { return ce::StateVector(e); }, env_);
  return py::make_tuple(ToNumpy(v), Steps());
}

void GymEnv::SetState(const py::handle& state, std::optional<int> steps) {
  const int dim = static_cast<int>(
      std::visit([](const auto& e) { return ce::StateFields(e).size(); }, env_));
  SetCoreEnvState(env_, VectorFrom(state, dim, name_ + ": the state"), steps);
}

int GymEnv::ObsDim() const {
  return std::visit([](const auto& e) { return ce::ObsDim(e); }, env_);
}

int GymEnv::ActionCount() const {
  if (const auto* d = std::get_if<ce::DiscreteEnv>(&env_)) return ce::NumActions(*d);
  return ce::ActionDim(std::get<ce::ContinuousEnv>(env_));
}

double GymEnv::ActionLow() const {
  if (const auto* c = std::get_if<ce::ContinuousEnv>(&env_)) return ce::ActionLow(*c);
  return 0.0;
}

double GymEnv::ActionHigh() const {
  if (const auto* c = std::get_if<ce::ContinuousEnv>(&env_)) return ce::ActionHigh(*c);
  return static_cast<double>(ActionCount() - 1);
}

py::list GymEnv::StateFields() const {
  py::list names;
  std::visit(
      [&](const auto& e) {
        for (std::string_view f : ce::StateFields(e)) names.append(py::str(f.data(), f.size()));
      },
      env_);
  return names;
}

int GymEnv::Steps() const { return CoreEnvSteps(env_); }

void BindGymEnv(py::module_& m) {
  py::class_<GymEnv>(m, "GymEnv", "One core/envs environment, Gymnasium's calling convention")
      .def(py::init<const std::string&, bool, double>(), py::arg("name"),
           py::arg("reward_noise") = false,
           py::arg("reward_noise_scale") = core::envs::kPaperRewardNoiseScale)
      .def("reset", &GymEnv::Reset, py::arg("seed") = py::none())
      .def("step", &GymEnv::Step, py::arg("action"))
      .def("get_state", &GymEnv::GetState)
      .def("set_state", &GymEnv::SetState, py::arg("state"), py::arg("steps") = py::none())
      .def_property_readonly("name", &GymEnv::Name)
      .def_property_readonly("discrete", &GymEnv::Discrete)
      .def_property_readonly("obs_dim", &GymEnv::ObsDim)
      .def_property_readonly("action_count", &GymEnv::ActionCount)
      .def_property_readonly("action_low", &GymEnv::ActionLow)
      .def_property_readonly("action_high", &GymEnv::ActionHigh)
      .def_property_readonly("state_fields", &GymEnv::StateFields)
      .def_property_readonly("steps", &GymEnv::Steps)
      .def_property_readonly("reward_noise", &GymEnv::RewardNoise);
}

}  // namespace swarm::python
