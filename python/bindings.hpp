#pragma once
/// The extension module bnl_swarm._core is put together from one binding function per concept
/// (python/module.cpp calls them in order).

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

namespace swarm::python {

namespace py = pybind11;

void BindErrors(py::module_& m);      ///< errors.cpp: C++ exceptions -> Python exceptions
void BindBayesLinReg(py::module_& m);  ///< bayes_linreg.cpp: Rng, BayesLinReg
void BindBandit(py::module_& m);       ///< bandit_agent.cpp: BanditAgent
void BindMdpAgent(py::module_& m);     ///< mdp_agent.cpp: MdpAgent, MdpPolicy
void BindGymEnv(py::module_& m);       ///< gym_env.cpp
void BindCartPoleVec(py::module_& m);  ///< cartpole_vec.cpp
void BindEnvVec(py::module_& m);       ///< env_vec.cpp
void BindFormationEnv(py::module_& m);  ///< formation_env.cpp
void BindDataPath(py::module_& m);      ///< data_path.cpp: cli/data_path.hpp

}  // namespace swarm::python
