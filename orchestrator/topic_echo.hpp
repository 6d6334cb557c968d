#pragma once
/// `swarm topics RUN_DIR` and `swarm echo RUN_DIR TOPIC`: the logic half (the DDS half is
/// orchestrator/topic_echo_node.hpp). The run's topics (idl/topic_names.hpp), what each carries,
/// and the echo's options, checked before anything joins the run.

#include <optional>
#include <string>
#include <vector>

namespace swarm::orchestrator {

struct TopicInfo {
  const char* name;         ///< e.g. "swarm/world_state"
  const char* type;         ///< the IDL type, idl/swarm.idl
  bool per_robot;           ///< published in the robots' partitions (swarm.robot.<i>)
  const char* description;  ///< one line
};

/// Every topic of a run, in idl/swarm.idl's order.
const std::vector<TopicInfo>& RunTopics();

/// The topic named `name`. Throws std::invalid_argument naming the topics (and the closest one)
/// for any other name.
const TopicInfo& FindTopic(const std::string& name);

struct EchoOptions {
  std::optional<int> count;  ///< stop after this many samples (printed lines)
  std::optional<int> robot;  ///< only this robot's samples
  bool secure{false};        ///< join with the run's observer identity
};

/// Checks the options against the run (robots formation robots, secure run or not). Throws
/// std::invalid_argument with one line naming the option and the problem.
void CheckEchoOptions(const EchoOptions& options, int robots, bool run_is_secure,
                      const std::string& topic);

}  // namespace swarm::orchestrator
