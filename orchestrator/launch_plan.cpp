#include "orchestrator/launch_plan.hpp"

#include <string>

#include "learner/checkpoint.hpp"
#include "orchestrator/host_launch.hpp"
#include "orchestrator/hung_agent_watch.hpp"

namespace swarm::orchestrator {

namespace {

// What every child's command line starts with: the executable, the resolved config, the domain
// and the run id.
ProcessSpec Child(const LaunchParams& p, const std::string& name, const char* exe) {
  ProcessSpec spec;
  spec.name = name;
  spec.argv = {(p.bin_dir / exe).string(), "--config",  p.config_yaml.string(),
               "--domain",                 std::to_string(p.domain_id), "--run-id",
               std::to_string(p.run_id), "--identities",
               (p.out_dir / "logs" / "identities").string()};
  spec.extra_env = {"CYCLONEDDS_URI=" + p.cyclone_xml.at(name)};
  spec.log_file = p.out_dir / "logs" / (name + ".log");
  return spec;
}

}  // namespace

std::vector<AgentProcess> AgentProcesses(const core::config::RunConfig& config) {
  std::vector<AgentProcess> out;
  for (const core::config::RobotRange& range : core::config::AgentProcessRanges(
           core::config::RobotCount(config.scenario), config.deployment)) {
    AgentProcess p;
    p.first_robot = range.first_robot;
    p.robot_count = range.robot_count;
    const int first = range.first_robot;
    p.name = p.robot_count == 1 ? "agent_" + std::to_string(first)
                                : "agents_" + std::to_string(first) + "-" +
                                      std::to_string(first + p.robot_count - 1);
    out.push_back(p);
  }
  return out;
}

int ProcessHost(const core::config::RunConfig& config, const std::string& process_name) {
  const core::config::HostsConfig& hosts = config.hosts;
  if (!core::config::IsMultiHost(hosts)) return -1;
  if (process_name == "world") return core::config::HostIndex(hosts, hosts.world);
  if (process_name == "learner") {
    return core::config::HostIndex(hosts, hosts.learner.empty() ? hosts.world : hosts.learner);
  }
  if (process_name == "orchestrator") return core::config::LocalHostIndex(hosts);
  for (const AgentProcess& agent : AgentProcesses(config)) {
    if (agent.name != process_name) continue;
    for (std::size_t i = 0; i < hosts.machines.size(); ++i) {
      for (int r : hosts.machines[i].robots) {
        if (r == agent.first_robot) return static_cast<int>(i);
      }
    }
  }
  return -1;
}

int LearnerIndex(const core::config::RunConfig& config) {
  return core::config::IsLearned(config.run.policy)
             ? 1 + core::config::AgentProcessCount(core::config::RobotCount(config.scenario),
                                                   config.deployment)
             : -1;
}

int LaunchedParticipants(const core::config::RunConfig& config) {
  return core::config::AgentProcessCount(core::config::RobotCount(config.scenario),
                                         config.deployment) +
         2 + (LearnerIndex(config) >= 0 ? 1 : 0);
}

std::vector<ProcessSpec> MakeLaunchPlan(const core::config::RunConfig& config,
                                        const LaunchParams& p) {
  const bool frozen = !p.serve_checkpoint.empty();
  std::vector<ProcessSpec> plan;
  ProcessSpec world = Child(p, "world", "swarm-world");
  world.argv.insert(world.argv.end(), {"--out", p.out_dir.string(), "--launch-ns",
                                       std::to_string(p.launch_unix_ns)});
  if (p.first_episode > 0) {
    world.argv.insert(world.argv.end(),
                      {"--first-episode", std::to_string(p.first_episode), "--append"});
  }
  // A crashed world is restarted: it continues at the first episode missing on disk.
  world.restart_on_crash = true;
  world.restart_args = {"--recover"};
  plan.push_back(world);

  for (const AgentProcess& host : AgentProcesses(config)) {
    ProcessSpec agent = Child(p, host.name, "swarm-agent");
    agent.argv.insert(agent.argv.end(), {"--robot-id", std::to_string(host.first_robot)});
    if (host.robot_count > 1) {
      agent.argv.insert(agent.argv.end(), {"--robots", std::to_string(host.robot_count)});
    }
    if (frozen) agent.argv.push_back("--frozen");
    // For the hung-agent watch, which reads it on this host only (hung_agent_watch.hpp).
    if (config.hosts.machines.empty()) {
      agent.argv.insert(agent.argv.end(),
                        {"--progress", ProgressFile(p.out_dir, host.name).string()});
    }
    if (p.resume && LearnerIndex(config) >= 0) {
      agent.argv.insert(agent.argv.end(),
                        {"--resume-from", learner::TrainingCheckpointPath(p.out_dir).string()});
    }
    agent.restart_on_crash = true;
    agent.restart_args = {"--rejoin"};
    plan.push_back(agent);
  }

  if (LearnerIndex(config) >= 0) {
    ProcessSpec learner = Child(p, "learner", "swarm-learner");
    learner.argv.insert(learner.argv.end(), {"--out", p.out_dir.string()});
    if (frozen) {
      learner.argv.insert(learner.argv.end(), {"--serve", p.serve_checkpoint.string()});
    } else if (p.resume) {
      learner.argv.push_back("--resume");
    }
    learner.restart_on_crash = true;
    learner.required = true;
    if (!frozen && !p.resume) learner.restart_args = {"--resume"};
    plan.push_back(learner);
  }
  if (core::config::IsMultiHost(config.hosts)) {
    for (ProcessSpec& spec : plan) {
      const int host = ProcessHost(config, spec.name);
      spec = OnHost(config.hosts.machines.at(static_cast<std::size_t>(host)), std::move(spec));
    }
  }
  return plan;
}

}  // namespace swarm::orchestrator
