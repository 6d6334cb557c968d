#include "robot_agent/agent_host_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "idl/entities.hpp"
#include "robot_agent/agent_node.hpp"

namespace swarm::robot_agent {

int RunAgentHost(const core::config::RunConfig& config, const AgentHostOptions& options) {
  const int robots = core::config::RobotCount(config.scenario);
  if (options.robot_count < 1 || options.first_robot < 0 ||
      options.first_robot + options.robot_count > robots) {
    throw std::invalid_argument(
        "robots " + std::to_string(options.first_robot) + " .. " +
        std::to_string(options.first_robot + options.robot_count - 1) +
        " are not all in the scenario (robots 0 .. " + std::to_string(robots - 1) + ")");
  }
  const wire::Participant participant(options.domain_id);
  std::vector<std::unique_ptr<AgentNode>> nodes;
  for (int i = 0; i < options.robot_count; ++i) {
    AgentNodeOptions node;
    node.domain_id = options.domain_id;
    node.run_id = options.run_id;
    node.identities = options.identities;
    node.robot_id = options.first_robot + i;
    node.rejoin = options.rejoin;
    node.frozen = options.frozen;
    nodes.push_back(std::make_unique<AgentNode>(config, participant, node));
  }
  std::vector<int> codes(nodes.size(), 0);
  {
    std::vector<std::jthread> threads;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      threads.emplace_back([&nodes, &codes, &options, i] {
        try {
          codes[i] = nodes[i]->Run();
        } catch (const std::exception& e) {
          // The process goes down with all its robots and the supervisor restarts it: the
          // other robots' threads are not waited for (they would only stall the restart).
          spdlog::error("swarm-agent {}: {}", options.first_robot + static_cast<int>(i),
                        e.what());
          std::_Exit(1);
        }
      });
    }
  }
  const bool timed_out = std::any_of(codes.begin(), codes.end(), [](int c) { return c == 3; });
  return timed_out ? 3 : 0;
}

}  // namespace swarm::robot_agent
