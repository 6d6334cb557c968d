#include "orchestrator/launch_plan.hpp"

namespace swarm::orchestrator {

int LaunchedParticipants(const core::config::RunConfig& config) {
  return core::config::RobotCount(config.scenario) + 2;
}

std::vector<ProcessSpec> MakeLaunchPlan(const core::config::RunConfig& config,
                                        const LaunchParams& p) {
  const std::vector<std::string> env = {"CYCLONEDDS_URI=" + p.cyclone_xml};
  const std::string domain = std::to_string(p.domain_id);
  const std::string run_id = std::to_string(p.run_id);
  const std::filesystem::path logs = p.out_dir / "logs";

  std::vector<ProcessSpec> plan;
  ProcessSpec world;
  world.name = "world";
  world.argv = {(p.bin_dir / "swarm-world").string(),
                "--config",
                p.config_yaml.string(),
                "--out",
                p.out_dir.string(),
                "--domain",
                domain,
                "--run-id",
                run_id,
                "--launch-ns",
                std::to_string(p.launch_unix_ns)};
  world.extra_env = env;
  world.log_file = logs / "world.log";
  plan.push_back(world);

  const int robots = core::config::RobotCount(config.scenario);
  for (int id = 0; id < robots; ++id) {
    ProcessSpec agent;
    agent.name = "agent_" + std::to_string(id);
    agent.argv = {(p.bin_dir / "swarm-agent").string(),
                  "--config",
                  p.config_yaml.string(),
                  "--robot-id",
                  std::to_string(id),
                  "--domain",
                  domain,
                  "--run-id",
                  run_id};
    agent.extra_env = env;
    agent.log_file = logs / (agent.name + ".log");
    agent.restart_on_crash = true;
    agent.restart_args = {"--rejoin"};
    plan.push_back(agent);
  }
  return plan;
}

}  // namespace swarm::orchestrator
