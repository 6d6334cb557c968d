#include "orchestrator/inproc_runner.hpp"

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot_agent/robot_agent.hpp"
#include "world_sim/run_recorder.hpp"
#include "world_sim/world.hpp"

namespace swarm::orchestrator {

namespace cf = core::formation;

InprocResult RunInproc(const core::config::RunConfig& config,
                       const std::optional<std::filesystem::path>& out_dir,
                       const InprocOptions& options) {
  const core::config::ConfigIssues issues = core::config::Validate(config);
  if (!issues.empty()) {
    throw std::invalid_argument("RunInproc: invalid config: " + core::config::ToString(issues[0]));
  }
  const core::config::ScenarioConfig& scenario = config.scenario;
  world_sim::World world(scenario, config.run.seed, options.run_id);
  std::vector<robot_agent::RobotAgent> agents;
  const int n = world.Layout().robot_count;
  agents.reserve(n);
  for (int i = 0; i < n; ++i) {
    agents.emplace_back(scenario, i, robot_agent::MakePolicy(config.run.policy, scenario),
                        config.run.seed);
  }
  world_sim::RunRecorder recorder(scenario, options.write_trajectories && out_dir.has_value());

  const auto start = std::chrono::steady_clock::now();
  std::vector<cf::AgentState> states(n);
  std::vector<cf::AgentState> inbox;
  std::vector<cf::Command> commands(n);
  for (int episode = 0; episode < config.run.episodes; ++episode) {
    world.ResetEpisode(episode);
    recorder.Record(world.Snapshot());
    while (!world.EpisodeDone()) {
      const cf::WorldSnapshot& snapshot = world.Snapshot();
      // Every agent publishes agent_state(k) first, then reads only its in-neighbours' states,
      // exactly as over DDS; robots in ascending id order.
      for (int i = 0; i < n; ++i) states[i] = robot_agent::AgentStateFromSnapshot(snapshot, i);
      for (int i = 0; i < n; ++i) {
        inbox.clear();
        for (int j : agents[i].InNeighbours()) inbox.push_back(states[j]);
        commands[i] = agents[i].Act(snapshot, inbox);
      }
      world.Step(commands);
      recorder.Record(world.Snapshot());
    }
  }
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;

  if (out_dir) {
    std::filesystem::create_directories(*out_dir);
    if (options.write_trajectories) recorder.WriteTrajectoriesCsv(*out_dir / "trajectories.csv");
    if (options.write_episodes) recorder.WriteEpisodesCsv(*out_dir / "episodes.csv");
  }
  return {recorder.Metrics(), wall.count()};
}

}  // namespace swarm::orchestrator
