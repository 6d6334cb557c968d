#include "orchestrator/topic_echo.hpp"

#include <stdexcept>

#include "cli/suggest.hpp"
#include "idl/topic_names.hpp"

namespace swarm::orchestrator {

const std::vector<TopicInfo>& RunTopics() {
  static const std::vector<TopicInfo> kTopics = {
      {wire::kWorldStateTopic, "swarm_wire::WorldState", false,
       "world -> agents: every body and every robot's outcome at each tick"},
      {wire::kAgentStateTopic, "swarm_wire::AgentState", true,
       "agent -> its graph neighbours: position and velocity (the consensus exchange)"},
      {wire::kCommandTopic, "swarm_wire::CommandBatch", true,
       "agent process -> world: its robots' commands for a tick, with the decisions' figures"},
      {wire::kExperienceTopic, "swarm_wire::Experience", false,
       "agents -> learner: transitions of an episode (echo prints their count)"},
      {wire::kPolicyTopic, "swarm_wire::Policy", false,
       "learner -> agents: a model version (echo prints its sizes, not its weights)"},
      {wire::kRunControlTopic, "swarm_wire::RunControl", false,
       "orchestrator -> all: start, pause, stop"},
  };
  return kTopics;
}

const TopicInfo& FindTopic(const std::string& name) {
  std::vector<std::string> names;
  for (const TopicInfo& t : RunTopics()) {
    if (name == t.name) return t;
    names.emplace_back(t.name);
  }
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  const std::optional<std::string> near = cli::Closest(name, names);
  throw std::invalid_argument("unknown topic '" + name + "'" +
                              (near ? " (did you mean " + *near + "?)" : "") + "; the run's topics: " +
                              list);
}

void CheckEchoOptions(const EchoOptions& options, int robots, bool run_is_secure,
                      const std::string& topic) {
  if (options.robot && *options.robot >= robots) {
    throw std::invalid_argument("--robot " + std::to_string(*options.robot) +
                                ": the run has robots 0.." + std::to_string(robots - 1));
  }
  if (options.robot && !FindTopic(topic).per_robot && topic != wire::kWorldStateTopic) {
    throw std::invalid_argument("--robot: " + topic + " is not a per-robot topic (world_state, "
                                "agent_state and command are)");
  }
  if (run_is_secure && !options.secure) {
    throw std::invalid_argument("the run uses DDS Security: add --secure to join with the "
                                "read-only observer identity it issued");
  }
  if (!run_is_secure && options.secure) {
    throw std::invalid_argument("--secure: the run does not use DDS Security");
  }
}

}  // namespace swarm::orchestrator
