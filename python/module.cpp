// The extension module bnl_swarm._core (python/bnl_swarm/__init__.py re-exports it).
#include "python/bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "bnl-swarm's C++ core: environments, the formation task and the learning core";
  swarm::python::BindErrors(m);
  swarm::python::BindBayesLinReg(m);
  swarm::python::BindBandit(m);
  swarm::python::BindMdpAgent(m);
  swarm::python::BindGymEnv(m);
  swarm::python::BindCartPoleVec(m);
  swarm::python::BindEnvVec(m);
  swarm::python::BindFormationEnv(m);
  swarm::python::BindDataPath(m);
}
