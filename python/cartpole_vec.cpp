#include "python/cartpole_vec.hpp"

#include <stdexcept>
#include <string>

#include "python/array_io.hpp"
#include "python/bindings.hpp"

namespace swarm::python {
namespace ce = core::envs;

CartPoleVec::CartPoleVec(int n) : n_(n) {
  if (n < 1) throw std::invalid_argument("make_vec: the number of copies must be >= 1");
  states_.resize(static_cast<std::size_t>(n));
  steps_.assign(static_cast<std::size_t>(n), 0);
  Reset(0);
}

void CartPoleVec::ResetCopy(int i) {
  states_[static_cast<std::size_t>(i)] = ce::DrawCartPoleStart(rngs_[static_cast<std::size_t>(i)]);
  steps_[static_cast<std::size_t>(i)] = 0;
}

void CartPoleVec::WriteObservation(int i, float* obs) const {
  const ce::CartPoleState& s = states_[static_cast<std::size_t>(i)];
  obs[0] = static_cast<float>(s.x);
  obs[1] = static_cast<float>(s.x_dot);
  obs[2] = static_cast<float>(s.theta);
  obs[3] = static_cast<float>(s.theta_dot);
}

py::tuple CartPoleVec::Reset(std::optional<std::uint64_t> seed) {
  if (seed) {
    rngs_.clear();
    rngs_.reserve(static_cast<std::size_t>(n_));
    for (int i = 0; i < n_; ++i) {
      rngs_.push_back(core::math::MakeRng(*seed, {kVecResetStream, static_cast<std::uint64_t>(i)}));
    }
  }
  py::array_t<float> obs({n_, ce::CartPole::kObsDim});
  float* o = obs.mutable_data();
  for (int i = 0; i < n_; ++i) {
    ResetCopy(i);
    WriteObservation(i, o + ce::CartPole::kObsDim * i);
  }
  return py::make_tuple(obs, py::dict());
}

py::tuple CartPoleVec::Step(const py::handle& actions) {
  if (!py::isinstance<py::array>(actions) && !py::isinstance<py::sequence>(actions)) {
    throw std::invalid_argument("CartPole-v1 x " + std::to_string(n_) +
                                ": the actions must be an integer array of shape (" +
                                std::to_string(n_) + ",)");
  }
  const py::array any = py::array::ensure(actions);
  if (!any || any.ndim() != 1 || any.shape(0) != n_ ||
      (any.dtype().kind() != 'i' && any.dtype().kind() != 'u')) {
    throw std::invalid_argument("CartPole-v1 x " + std::to_string(n_) +
                                ": the actions must be an integer array of shape (" +
                                std::to_string(n_) + ",), got shape " + ShapeText(actions) +
                                (any ? " of dtype " + std::string(py::str(any.dtype())) : ""));
  }
  using Int64Array = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
  const Int64Array a = Int64Array::ensure(any);
  const std::int64_t* act = a.data();
  for (int i = 0; i < n_; ++i) {
    if (act[i] != 0 && act[i] != 1) {
      throw std::invalid_argument("CartPole-v1 x " + std::to_string(n_) + ": action " +
                                  std::to_string(i) + " is " + std::to_string(act[i]) +
                                  ", must be 0 or 1");
    }
  }
  constexpr int kDim = ce::CartPole::kObsDim;
  py::array_t<float> obs({n_, kDim});
  py::array_t<double> rewards(n_);
  py::array_t<bool> terminated(n_);
  py::array_t<bool> truncated(n_);
  py::array_t<float> final_obs({n_, kDim});
  py::array_t<bool> has_final(n_);
  float* o = obs.mutable_data();
  double* r = rewards.mutable_data();
  bool* term = terminated.mutable_data();
  bool* trunc = truncated.mutable_data();
  float* fo = final_obs.mutable_data();
  bool* hf = has_final.mutable_data();
  {
    // The batch loop touches only C++ memory: other Python threads may run meanwhile.
    py::gil_scoped_release release;
    for (int i = 0; i < n_; ++i) {
      ce::CartPoleState& s = states_[static_cast<std::size_t>(i)];
      s = ce::CartPoleDynamics(s, static_cast<int>(act[i]));
      const std::int64_t steps = ++steps_[static_cast<std::size_t>(i)];
      // An episode never continues past its end here, so every step earns CartPole's 1.0.
      r[i] = 1.0;
      term[i] = ce::CartPoleOutOfBounds(s);
      trunc[i] = steps >= ce::CartPole::kMaxSteps;
      hf[i] = term[i] || trunc[i];
      WriteObservation(i, fo + kDim * i);
      if (hf[i]) ResetCopy(i);
      WriteObservation(i, o + kDim * i);
    }
  }
  py::dict info;
  info["final_observation"] = final_obs;
  info["_final_observation"] = has_final;
  return py::make_tuple(obs, rewards, terminated, truncated, info);
}

py::tuple CartPoleVec::GetState() const {
  py::array_t<double> states({n_, ce::CartPole::kStateDim});
  py::array_t<std::int64_t> steps(n_);
  double* s = states.mutable_data();
  for (int i = 0; i < n_; ++i) {
    const ce::CartPoleState& c = states_[static_cast<std::size_t>(i)];
    s[4 * i] = c.x;
    s[4 * i + 1] = c.x_dot;
    s[4 * i + 2] = c.theta;
    s[4 * i + 3] = c.theta_dot;
    steps.mutable_data()[i] = steps_[static_cast<std::size_t>(i)];
  }
  return py::make_tuple(states, steps);
}

void CartPoleVec::SetState(const py::handle& states, const py::handle& steps) {
  const Eigen::MatrixXd s =
      MatrixFrom(states, n_, ce::CartPole::kStateDim, "CartPole-v1 vector: the states");
  const Eigen::VectorXd k = VectorFrom(steps, n_, "CartPole-v1 vector: the steps");
  for (int i = 0; i < n_; ++i) {
    if (k(i) < 0 || k(i) != static_cast<double>(static_cast<std::int64_t>(k(i)))) {
      throw std::invalid_argument("CartPole-v1 vector: steps must be integers >= 0");
    }
  }
  for (int i = 0; i < n_; ++i) {
    states_[static_cast<std::size_t>(i)] = {s(i, 0), s(i, 1), s(i, 2), s(i, 3)};
    steps_[static_cast<std::size_t>(i)] = static_cast<std::int64_t>(k(i));
  }
}

void BindCartPoleVec(py::module_& m) {
  py::class_<CartPoleVec>(m, "CartPoleVec", "N copies of CartPole-v1 stepped in C++ in one call")
      .def(py::init<int>(), py::arg("num_envs"))
      .def("reset", &CartPoleVec::Reset, py::arg("seed") = py::none())
      .def("step", &CartPoleVec::Step, py::arg("actions"))
      .def("get_state", &CartPoleVec::GetState)
      .def("set_state", &CartPoleVec::SetState, py::arg("states"), py::arg("steps"))
      .def_property_readonly("num_envs", &CartPoleVec::NumEnvs);
}

}  // namespace swarm::python
