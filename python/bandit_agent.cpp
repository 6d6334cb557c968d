// Python bindings of the contextual-bandit agents of the Mushroom experiment (paper §VII-A;
// core/learning/bandit_agent.hpp): BNL-IDS, BNL-TS, Boot-TS, BNN-TS, uniform, greedy, with the
// project's default configuration (BanditAgentConfig) and the initial round-robin pulls.
#include <stdexcept>
#include <string>

#include "core/learning/bandit_agent.hpp"
#include "python/array_io.hpp"
#include "python/bindings.hpp"

namespace swarm::python {
namespace cl = core::learning;

namespace {

class PyBanditAgent {
 public:
  PyBanditAgent(const std::string& algorithm, int context_dim, int num_actions,
                core::math::Rng& init_rng, int initial_pulls)
      : context_dim_(context_dim),
        num_actions_(num_actions),
        agent_(Parse(algorithm), context_dim, num_actions, Config(initial_pulls), init_rng) {}

  int Act(const py::handle& x, core::math::Rng& rng) { return agent_.Act(Context(x), rng); }
  void Observe(const py::handle& x, int action, double reward, core::math::Rng& rng) {
    if (action < 0 || action >= num_actions_) {
      throw std::invalid_argument("BanditAgent.observe: action " + std::to_string(action) +
                                  " is outside [0, " + std::to_string(num_actions_) + ")");
    }
    agent_.Observe(Context(x), action, reward, rng);
  }
  std::string Algorithm() const { return std::string(cl::Name(agent_.Algorithm())); }

 private:
  static cl::BanditAlgorithm Parse(const std::string& name) {
    const std::optional<cl::BanditAlgorithm> a = cl::ParseBanditAlgorithm(name);
    if (!a) {
      throw std::invalid_argument("unknown bandit algorithm '" + name +
                                  "' (bnl-ids, bnl-ts, boot-ts, bnn-ts, uniform, greedy)");
    }
    return *a;
  }
  static cl::BanditAgentConfig Config(int initial_pulls) {
    cl::BanditAgentConfig c;
    c.initial_pulls = initial_pulls;
    cl::Validate(c);
    return c;
  }
  Eigen::VectorXf Context(const py::handle& x) const {
    return VectorFrom(x, context_dim_, "BanditAgent: the context").cast<float>();
  }

  int context_dim_;
  int num_actions_;
  cl::BanditAgent agent_;
};

}  // namespace

void BindBandit(py::module_& m) {
  py::class_<PyBanditAgent>(m, "BanditAgent",
                            "A contextual-bandit agent of the Mushroom experiment (paper §VII-A)")
      .def(py::init<const std::string&, int, int, core::math::Rng&, int>(),
           py::arg("algorithm"), py::arg("context_dim"), py::arg("num_actions"),
           py::arg("init_rng"), py::arg("initial_pulls") = cl::BanditAgentConfig{}.initial_pulls)
      .def("act", &PyBanditAgent::Act, py::arg("context"), py::arg("rng"))
      .def("observe", &PyBanditAgent::Observe, py::arg("context"), py::arg("action"),
           py::arg("reward"), py::arg("rng"))
      .def_property_readonly("algorithm", &PyBanditAgent::Algorithm);
}

}  // namespace swarm::python
