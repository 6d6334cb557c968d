#include "python/env_vec.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <stdexcept>

#include "python/array_io.hpp"
#include "python/bindings.hpp"
#include "python/cartpole_vec.hpp"

namespace swarm::python {
namespace ce = core::envs;

EnvVec::EnvVec(const std::string& name, int n) : name_(name) {
  if (n < 1) throw std::invalid_argument("make_vec: the number of copies must be >= 1");
  envs_.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) envs_.push_back(MakeCoreEnv(name));
  Reset(0);
}

std::string EnvVec::What() const { return name_ + " x " + std::to_string(NumEnvs()); }

bool EnvVec::Discrete() const { return std::holds_alternative<ce::DiscreteEnv>(envs_.front()); }

int EnvVec::ObsDim() const {
  return std::visit([](const auto& e) { return ce::ObsDim(e); }, envs_.front());
}

int EnvVec::ActionCount() const {
  if (const auto* d = std::get_if<ce::DiscreteEnv>(&envs_.front())) return ce::NumActions(*d);
  return ce::ActionDim(std::get<ce::ContinuousEnv>(envs_.front()));
}

Eigen::VectorXf EnvVec::ResetCopy(int i) {
  core::math::Rng& rng = rngs_[static_cast<std::size_t>(i)];
  return std::visit([&](auto& e) { return ce::Reset(e, rng); }, envs_[static_cast<std::size_t>(i)]);
}

py::tuple EnvVec::Reset(std::optional<std::uint64_t> seed) {
  const int n = NumEnvs();
  if (seed) {
    rngs_.clear();
    for (int i = 0; i < n; ++i) {
      rngs_.push_back(core::math::MakeRng(*seed, {kVecResetStream, static_cast<std::uint64_t>(i)}));
    }
  }
  const int dim = ObsDim();
  py::array_t<float> obs({n, dim});
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXf o = ResetCopy(i);
    std::copy(o.data(), o.data() + dim, obs.mutable_data() + static_cast<std::ptrdiff_t>(i) * dim);
  }
  return py::make_tuple(obs, py::dict());
}

py::tuple EnvVec::Step(const py::handle& actions) {
  const int n = NumEnvs();
  const int count = ActionCount();
  // Every action is checked before any copy moves.
  std::vector<int> discrete;
  Eigen::MatrixXd continuous;
  if (Discrete()) {
    const py::array any = py::array::ensure(actions);
    if (!any || any.ndim() != 1 || any.shape(0) != n ||
        (any.dtype().kind() != 'i' && any.dtype().kind() != 'u')) {
      throw std::invalid_argument(What() + ": the actions must be an integer array of shape (" +
                                  std::to_string(n) + ",), got shape " + ShapeText(actions));
    }
    using Int64Array = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
    const Int64Array a = Int64Array::ensure(any);
    for (int i = 0; i < n; ++i) {
      if (a.data()[i] < 0 || a.data()[i] >= count) {
        throw std::invalid_argument(What() + ": action " + std::to_string(i) + " is " +
                                    std::to_string(a.data()[i]) + ", must be in [0, " +
                                    std::to_string(count) + ")");
      }
      discrete.push_back(static_cast<int>(a.data()[i]));
    }
  } else {
    const py::array any = py::array::ensure(actions);
    const bool flat = count == 1 && any && any.ndim() == 1;
    continuous = flat ? Eigen::MatrixXd(VectorFrom(actions, n, What() + ": the actions"))
                      : MatrixFrom(actions, n, count, What() + ": the actions");
  }
  const int dim = ObsDim();
  py::array_t<float> obs({n, dim});
  py::array_t<double> rewards(n);
  py::array_t<bool> terminated(n);
  py::array_t<bool> truncated(n);
  py::array_t<float> final_obs({n, dim});
  py::array_t<bool> has_final(n);
  float* o = obs.mutable_data();
  float* fo = final_obs.mutable_data();
  {
    // The loop touches only C++ memory: other Python threads may run meanwhile.
    py::gil_scoped_release release;
    for (int i = 0; i < n; ++i) {
      CoreEnv& env = envs_[static_cast<std::size_t>(i)];
      const ce::EnvStep step =
          Discrete() ? ce::Step(std::get<ce::DiscreteEnv>(env), discrete[static_cast<std::size_t>(i)])
                     : ce::Step(std::get<ce::ContinuousEnv>(env),
                                Eigen::VectorXd(continuous.row(i).transpose()));
      rewards.mutable_data()[i] = step.reward;
      terminated.mutable_data()[i] = step.terminated;
      truncated.mutable_data()[i] = step.truncated;
      const bool ended = step.terminated || step.truncated;
      has_final.mutable_data()[i] = ended;
      const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(i) * dim;
      std::copy(step.observation.data(), step.observation.data() + dim, fo + row);
      const Eigen::VectorXf next = ended ? ResetCopy(i) : step.observation;
      std::copy(next.data(), next.data() + dim, o + row);
    }
  }
  py::dict info;
  info["final_observation"] = final_obs;
  info["_final_observation"] = has_final;
  return py::make_tuple(obs, rewards, terminated, truncated, info);
}

py::tuple EnvVec::GetState() const {
  const int n = NumEnvs();
  const Eigen::VectorXd first =
      std::visit([](const auto& e) { return ce::StateVector(e); }, envs_.front());
  Eigen::MatrixXd states(n, first.size());
  py::array_t<std::int64_t> steps(n);
  for (int i = 0; i < n; ++i) {
    const CoreEnv& env = envs_[static_cast<std::size_t>(i)];
    states.row(i) = std::visit([](const auto& e) { return ce::StateVector(e); }, env).transpose();
    steps.mutable_data()[i] = CoreEnvSteps(env);
  }
  return py::make_tuple(MatrixToNumpy(states), steps);
}

void EnvVec::SetState(const py::handle& states, const py::handle& steps) {
  const int n = NumEnvs();
  const int dim = static_cast<int>(
      std::visit([](const auto& e) { return ce::StateFields(e).size(); }, envs_.front()));
  const Eigen::MatrixXd s = MatrixFrom(states, n, dim, What() + ": the states");
  const Eigen::VectorXd k = VectorFrom(steps, n, What() + ": the steps");
  for (int i = 0; i < n; ++i) {
    if (k(i) < 0 || k(i) != std::floor(k(i))) {
      throw std::invalid_argument(What() + ": steps must be integers >= 0");
    }
  }
  // Each copy is set on its own first, so a state refused by copy j leaves none changed.
  std::vector<CoreEnv> next = envs_;
  for (int i = 0; i < n; ++i) {
    SetCoreEnvState(next[static_cast<std::size_t>(i)], s.row(i).transpose(),
                    static_cast<int>(k(i)));
  }
  envs_ = std::move(next);
}

void BindEnvVec(py::module_& m) {
  py::class_<EnvVec>(m, "EnvVec", "N copies of any core/envs environment stepped in one call")
      .def(py::init<const std::string&, int>(), py::arg("name"), py::arg("num_envs"))
      .def("reset", &EnvVec::Reset, py::arg("seed") = py::none())
      .def("step", &EnvVec::Step, py::arg("actions"))
      .def("get_state", &EnvVec::GetState)
      .def("set_state", &EnvVec::SetState, py::arg("states"), py::arg("steps"))
      .def_property_readonly("name", &EnvVec::Name)
      .def_property_readonly("num_envs", &EnvVec::NumEnvs)
      .def_property_readonly("discrete", &EnvVec::Discrete)
      .def_property_readonly("obs_dim", &EnvVec::ObsDim)
      .def_property_readonly("action_count", &EnvVec::ActionCount);
}

}  // namespace swarm::python
