// Python bindings of the single-process MDP agent (core/learning/mdp_agent.hpp, paper §V-B,
// §VII-B: bnl-ids, bnl-ts, dqn) and of a saved policy. save() writes the agent's current policy
// (the published C51 network with the actor's posteriors, as they stand) in the learner's
// policy-checkpoint container (learner/checkpoint.hpp), header policy = the algorithm,
// scenario = the `task` label; MdpPolicy.load reads it (or a formation checkpoint such as
// models/*.ckpt, whose first model it takes) and acts greedily on the C51 means, the evaluation
// rule of every variant.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/learning/mdp_agent.hpp"
#include "learner/checkpoint.hpp"
#include "python/array_io.hpp"
#include "python/bindings.hpp"

namespace swarm::python {
namespace cl = core::learning;

namespace {

Eigen::VectorXf Observation(const py::handle& x, int obs_dim, const std::string& what) {
  return VectorFrom(x, obs_dim, what).cast<float>();
}

void CheckAction(int action, int num_actions, const std::string& what) {
  if (action < 0 || action >= num_actions) {
    throw std::invalid_argument(what + ": action " + std::to_string(action) + " is outside [0, " +
                                std::to_string(num_actions) + ")");
  }
}

class PyMdpAgent {
 public:
  PyMdpAgent(const std::string& algorithm, int obs_dim, int num_actions, core::math::Rng& init_rng,
             const std::vector<int>& hidden_sizes, int learning_starts, int train_interval,
             int target_update_interval, int batch_size, double discount, int n_step)
      : algorithm_(Parse(algorithm)),
        obs_dim_(obs_dim),
        num_actions_(num_actions),
        agent_(obs_dim, num_actions,
               Config(algorithm_, hidden_sizes, learning_starts, train_interval,
                      target_update_interval, batch_size, discount, n_step),
               init_rng) {}

  void StartEpisode(core::math::Rng& rng) { agent_.StartEpisode(rng); }
  int Act(const py::handle& obs, core::math::Rng& rng) {
    return agent_.Act(Observation(obs, obs_dim_, "MdpAgent.act: obs"), rng);
  }
  void Observe(const py::handle& obs, int action, double reward, const py::handle& next_obs,
               bool terminal, core::math::Rng& rng) {
    CheckAction(action, num_actions_, "MdpAgent.observe");
    cl::Transition t;
    t.obs = Observation(obs, obs_dim_, "MdpAgent.observe: obs");
    t.action = action;
    t.reward = reward;
    t.next_obs = Observation(next_obs, obs_dim_, "MdpAgent.observe: next_obs");
    t.terminal = terminal;
    agent_.Observe(t, rng);
  }
  void EndEpisode() { agent_.EndEpisode(); }
  void Train(int steps, core::math::Rng& rng) {
    if (steps < 1) throw std::invalid_argument("MdpAgent.train: steps must be >= 1");
    agent_.Train(steps, rng);
  }
  void Publish() { agent_.Publish(); }

  void Save(const std::filesystem::path& path, const std::string& task) const {
    cl::QPolicySnapshot snapshot = agent_.Learner().Latest();
    // The actor's posteriors carry its rank-one updates since the last publication.
    const std::vector<core::math::BayesLinReg>& posteriors = agent_.Actor().Posteriors();
    for (std::size_t a = 0; a < snapshot.posteriors.size() && a < posteriors.size(); ++a) {
      snapshot.posteriors[a] = posteriors[a].State();
    }
    learner::PolicyCheckpoint ckpt;
    ckpt.header.policy = std::string(cl::MdpAlgorithmName(algorithm_));
    ckpt.header.sharing = "shared";
    ckpt.header.models = 1;
    ckpt.header.obs_dim = obs_dim_;
    ckpt.header.scenario = task;
    ckpt.header.episodes = 0;
    ckpt.models.push_back(std::move(snapshot));
    learner::WritePolicyCheckpoint(path, ckpt);
  }

  std::string Algorithm() const { return std::string(cl::MdpAlgorithmName(algorithm_)); }
  std::int64_t Steps() const { return agent_.Steps(); }
  std::int64_t TrainSteps() const { return agent_.Learner().TrainSteps(); }
  std::uint32_t Version() const { return agent_.Actor().Version(); }
  int LastGreedy() const { return agent_.Actor().LastDecision().greedy; }
  py::object LastValues() const { return ToNumpy(agent_.Actor().LastDecision().value); }
  py::object LastEpistemicVariance() const {
    return ToNumpy(agent_.Actor().LastDecision().zeta2);
  }

 private:
  static cl::MdpAlgorithm Parse(const std::string& name) {
    const std::optional<cl::MdpAlgorithm> a = cl::ParseMdpAlgorithm(name);
    if (!a || cl::IsBootstrapped(*a)) {
      throw std::invalid_argument("unknown MDP algorithm '" + name + "' (bnl-ids, bnl-ts, dqn)");
    }
    return *a;
  }
  static cl::MdpAgentConfig Config(cl::MdpAlgorithm algorithm, const std::vector<int>& hidden,
                                   int learning_starts, int train_interval,
                                   int target_update_interval, int batch_size, double discount,
                                   int n_step) {
    cl::MdpAgentConfig base;
    base.learner.network.hidden_sizes = hidden;
    base.learner.batch_size = batch_size;
    base.learner.discount = discount;
    base.learning_starts = learning_starts;
    base.train_interval = train_interval;
    base.target_update_interval = target_update_interval;
    base.n_step = n_step;
    cl::MdpAgentConfig config = cl::MakeMdpAgentConfig(algorithm, base);
    cl::Validate(config);
    return config;
  }

  cl::MdpAlgorithm algorithm_;
  int obs_dim_;
  int num_actions_;
  cl::MdpAgent agent_;
};

class MdpPolicy {
 public:
  explicit MdpPolicy(const std::filesystem::path& path) : actor_(cl::MdpGreedy{}) {
    learner::PolicyCheckpoint ckpt = learner::ReadPolicyCheckpoint(path);
    policy_ = ckpt.header.policy;
    task_ = ckpt.header.scenario;
    actor_.Install(ckpt.models.front());
  }
  int Act(const py::handle& obs) {
    return actor_.Act(Observation(obs, actor_.ObsDim(), "MdpPolicy.act: obs"), rng_);
  }
  py::object Values() const { return ToNumpy(actor_.LastDecision().value); }
  int ObsDim() const { return actor_.ObsDim(); }
  int NumActions() const { return actor_.NumActions(); }
  const std::string& Policy() const { return policy_; }
  const std::string& Task() const { return task_; }

 private:
  cl::QActor actor_;
  // The greedy rule draws nothing; Act's signature asks for an engine.
  core::math::Rng rng_{0};
  std::string policy_;
  std::string task_;
};

}  // namespace

void BindMdpAgent(py::module_& m) {
  const cl::MdpAgentConfig d;
  py::class_<PyMdpAgent>(m, "MdpAgent", "BNL-IDS / BNL-TS / DQN for episodic MDPs (paper §V-B)")
      .def(py::init<const std::string&, int, int, core::math::Rng&, const std::vector<int>&, int,
                    int, int, int, double, int>(),
           py::arg("algorithm"), py::arg("obs_dim"), py::arg("num_actions"), py::arg("init_rng"),
           py::arg("hidden_sizes") = d.learner.network.hidden_sizes,
           py::arg("learning_starts") = d.learning_starts,
           py::arg("train_interval") = d.train_interval,
           py::arg("target_update_interval") = d.target_update_interval,
           py::arg("batch_size") = d.learner.batch_size, py::arg("discount") = d.learner.discount,
           py::arg("n_step") = d.n_step)
      .def("start_episode", &PyMdpAgent::StartEpisode, py::arg("rng"))
      .def("act", &PyMdpAgent::Act, py::arg("obs"), py::arg("rng"))
      .def("observe", &PyMdpAgent::Observe, py::arg("obs"), py::arg("action"), py::arg("reward"),
           py::arg("next_obs"), py::arg("terminal"), py::arg("rng"),
           "Stores the transition; trains and publishes on the agent's schedule")
      .def("end_episode", &PyMdpAgent::EndEpisode)
      .def("train", &PyMdpAgent::Train, py::arg("steps"), py::arg("rng"),
           "Minibatch steps now, outside the schedule (nothing before any transition)")
      .def("publish", &PyMdpAgent::Publish,
           "Target sync and posterior refit now; the actor takes the new model (version + 1)")
      .def("save", &PyMdpAgent::Save, py::arg("path"), py::arg("task") = "",
           "Writes the current policy as a policy checkpoint (MdpPolicy reads it)")
      .def_property_readonly("algorithm", &PyMdpAgent::Algorithm)
      .def_property_readonly("steps", &PyMdpAgent::Steps)
      .def_property_readonly("train_steps", &PyMdpAgent::TrainSteps)
      .def_property_readonly("version", &PyMdpAgent::Version)
      .def_property_readonly("last_greedy", &PyMdpAgent::LastGreedy)
      .def_property_readonly("last_values", &PyMdpAgent::LastValues)
      .def_property_readonly("last_epistemic_variance", &PyMdpAgent::LastEpistemicVariance);

  py::class_<MdpPolicy>(m, "MdpPolicy", "A saved policy, acting greedily on its C51 means")
      .def(py::init<const std::filesystem::path&>(), py::arg("path"))
      .def("act", &MdpPolicy::Act, py::arg("obs"))
      .def_property_readonly("last_values", &MdpPolicy::Values)
      .def_property_readonly("obs_dim", &MdpPolicy::ObsDim)
      .def_property_readonly("num_actions", &MdpPolicy::NumActions)
      .def_property_readonly("policy", &MdpPolicy::Policy)
      .def_property_readonly("task", &MdpPolicy::Task);
}

}  // namespace swarm::python
