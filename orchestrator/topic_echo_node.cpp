#include "orchestrator/topic_echo_node.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "idl/entities.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/topic_names.hpp"
#include "orchestrator/observer_file.hpp"

namespace swarm::orchestrator {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// How often the echo looks for a signal and checks that the run still runs.
constexpr auto kPollPeriod = std::chrono::milliseconds(200);

// Never slows a writer (no acknowledgements) and keeps a burst of samples between two takes.
wire::Qos ObserverQos() {
  wire::Qos qos;
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 64);
  dds_qset_durability(qos.get(), DDS_DURABILITY_VOLATILE);
  return qos;
}

// The run's DDS side from observe.json, after the options are checked against it; the calling
// thread then lives in the run's network namespace.
ObserverInfo JoinRun(const std::filesystem::path& run_dir, const std::string& topic,
                    const EchoOptions& options) {
  const ObserverInfo info = ReadObserverFile(run_dir);
  if (!info.dds) {
    throw std::invalid_argument(run_dir.string() + " holds an in-process run (--transport "
                                "inproc): it has no DDS traffic to observe");
  }
  CheckEchoOptions(options, info.dds->robots, info.dds->secure, topic);
  const std::string& ns = info.dds->network_namespace;
  if (!ns.empty()) {
    const int fd = open(ns.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || setns(fd, CLONE_NEWNET) != 0) {
      const std::string why = std::strerror(errno);
      if (fd >= 0) close(fd);
      throw std::runtime_error("cannot join the run's network namespace " + ns + ": " + why +
                               " (it needs the privilege the run had: root)");
    }
    close(fd);
  }
  return info;
}

// The partitions a reader of `t` joins: every robot's (or robot `robot`'s) for a per-robot
// topic, the default one otherwise.
std::vector<std::string> PartitionsOf(const TopicInfo& t, int robots, std::optional<int> robot) {
  if (!t.per_robot) return {};
  if (robot) return {wire::RobotPartition(*robot)};
  return wire::RobotPartitions(robots);
}

json Body(const swarm_wire_BodyState& b) {
  return {{"id", b.id}, {"kind", b.kind == swarm_wire_kBodyRobot ? "robot" : "obstacle"},
          {"px", b.px}, {"py", b.py}, {"vx", b.vx}, {"vy", b.vy}, {"heading", b.heading},
          {"radius", b.radius}};
}

json Outcome(const swarm_wire_RobotOutcome& r) {
  return {{"robot_id", r.robot_id}, {"reward", r.reward}, {"done", r.done},
          {"collided", r.collided}, {"at_goal", r.at_goal}, {"held", r.held}};
}

json ToJson(const swarm_wire_WorldState& m, std::optional<int> robot) {
  json bodies = json::array(), robots = json::array();
  for (std::uint32_t i = 0; i < m.bodies._length; ++i) {
    if (!robot || static_cast<int>(m.bodies._buffer[i].id) == *robot) {
      bodies.push_back(Body(m.bodies._buffer[i]));
    }
  }
  for (std::uint32_t i = 0; i < m.robots._length; ++i) {
    if (!robot || static_cast<int>(m.robots._buffer[i].robot_id) == *robot) {
      robots.push_back(Outcome(m.robots._buffer[i]));
    }
  }
  return {{"run_id", std::to_string(m.run_id)}, {"episode", m.episode}, {"tick", m.tick},
          {"phase", m.phase}, {"end", m.end}, {"held_commands", m.held_commands},
          {"policy_version", m.policy_version}, {"bodies", bodies}, {"robots", robots}};
}

json ToJson(const swarm_wire_AgentState& m, std::optional<int>) {
  return {{"robot_id", m.robot_id}, {"run_id", std::to_string(m.run_id)},
          {"episode", m.episode}, {"tick", m.tick}, {"px", m.px}, {"py", m.py}, {"vx", m.vx},
          {"vy", m.vy}};
}

json ToJson(const swarm_wire_RobotCommand& c) {
  return {{"robot_id", c.robot_id}, {"speed", c.speed}, {"heading_change", c.heading_change},
          {"action_index", c.action_index}, {"policy_version", c.policy_version},
          {"missing_neighbours", c.missing_neighbours}, {"zeta", c.zeta},
          {"explored", c.explored}, {"rho2", c.rho2}, {"noise_variance", c.noise_variance},
          {"ratio", c.ratio}, {"epistemic_gate", c.epistemic_gate}};
}

// One agent process's batch; with --robot, its commands of that robot only.
json ToJson(const swarm_wire_CommandBatch& m, std::optional<int> robot) {
  json drops = json::array();
  for (std::uint32_t d : m.dropped_by_reason) drops.push_back(d);
  json commands = json::array();
  for (std::uint32_t i = 0; i < m.commands._length; ++i) {
    if (!robot || static_cast<int>(m.commands._buffer[i].robot_id) == *robot) {
      commands.push_back(ToJson(m.commands._buffer[i]));
    }
  }
  return {{"first_robot", m.first_robot}, {"run_id", std::to_string(m.run_id)},
          {"episode", m.episode}, {"tick", m.tick}, {"dropped_samples", m.dropped_samples},
          {"dropped_by_reason", drops}, {"commands", commands}};
}

json ToJson(const swarm_wire_Experience& m, std::optional<int>) {
  return {{"robot_id", m.robot_id}, {"run_id", std::to_string(m.run_id)},
          {"episode", m.episode}, {"batch_index", m.batch_index}, {"source", m.source},
          {"last_of_episode", m.last_of_episode}, {"policy_version", m.policy_version},
          {"transitions", m.transitions._length}};
}

json ToJson(const swarm_wire_Policy& m, std::optional<int>) {
  json layers = json::array();
  for (std::uint32_t i = 0; i < m.layer_sizes._length; ++i) layers.push_back(m.layer_sizes._buffer[i]);
  return {{"run_id", std::to_string(m.run_id)}, {"version", m.version},
          {"transitions", m.transitions}, {"num_actions", m.num_actions}, {"atoms", m.atoms},
          {"layer_sizes", layers}, {"weights", m.weights._length},
          {"posteriors", m.posteriors._length}};
}

json ToJson(const swarm_wire_RunControl& m, std::optional<int>) {
  return {{"run_id", std::to_string(m.run_id)}, {"command", m.command},
          {"episode_budget", m.episode_budget}, {"mode", m.mode}};
}

// The echo loop of one topic type.
template <typename T>
int Echo(const wire::Participant& participant, const wire::Topic<T>& topic,
         const std::vector<std::string>& partitions,
         const EchoOptions& options, pid_t run_pid, const SignalWatch& signals, std::ostream& out) {
  const wire::Subscriber subscriber(participant, partitions);
  const wire::Reader<T> reader(subscriber, topic, ObserverQos());
  wire::WaitSet waitset(participant);
  waitset.AttachReader(reader.get());
  int printed = 0;
  auto checked = Clock::now();
  for (;;) {
    if (signals.Pending() != 0) return 130;
    if (Clock::now() - checked > std::chrono::seconds(1)) {
      checked = Clock::now();
      if (kill(run_pid, 0) != 0 && errno == ESRCH) return 0;  // the run has ended
    }
    waitset.Wait(kPollPeriod);
    reader.TakeAll([&](const T& sample) {
      if (options.count && printed >= *options.count) return;
      out << ToJson(sample, options.robot).dump() << '\n';
      ++printed;
    });
    out.flush();
    if (options.count && printed >= *options.count) return 0;
  }
}

}  // namespace

int ListTopics(const std::filesystem::path& run_dir, bool secure, std::ostream& out) {
  EchoOptions options;
  options.secure = secure;
  const ObservedDds dds = *JoinRun(run_dir, wire::kWorldStateTopic, options).dds;
  const wire::Participant participant(dds.domain_id, dds.observer_cyclone_xml);
  const auto world_state = wire::WorldStateTopic(participant);
  const auto agent_state = wire::AgentStateTopic(participant);
  const auto command = wire::CommandTopic(participant);
  const auto experience = wire::ExperienceTopic(participant);
  const auto policy = wire::PolicyTopic(participant);
  const auto run_control = wire::RunControlTopic(participant);
  std::vector<wire::Subscriber> subscribers;
  subscribers.reserve(RunTopics().size());
  for (const TopicInfo& t : RunTopics()) {
    subscribers.emplace_back(participant, PartitionsOf(t, dds.robots, std::nullopt));
  }
  const wire::Reader<swarm_wire_WorldState> r0(subscribers[0], world_state, ObserverQos());
  const wire::Reader<swarm_wire_AgentState> r1(subscribers[1], agent_state, ObserverQos());
  const wire::Reader<swarm_wire_CommandBatch> r2(subscribers[2], command, ObserverQos());
  const wire::Reader<swarm_wire_Experience> r3(subscribers[3], experience, ObserverQos());
  const wire::Reader<swarm_wire_Policy> r4(subscribers[4], policy, ObserverQos());
  const wire::Reader<swarm_wire_RunControl> r5(subscribers[5], run_control, ObserverQos());
  std::this_thread::sleep_for(kDiscoveryWait);
  const std::uint32_t writers[] = {r0.Matched(), r1.Matched(), r2.Matched(),
                                   r3.Matched(), r4.Matched(), r5.Matched()};
  for (std::size_t k = 0; k < RunTopics().size(); ++k) {
    const TopicInfo& t = RunTopics()[k];
    out << json{{"topic", t.name},
                {"type", t.type},
                {"partitions", t.per_robot ? "swarm.robot.<i>" : "default"},
                {"writers", writers[k]},
                {"description", t.description}}
               .dump()
        << '\n';
  }
  return 0;
}

int EchoTopic(const std::filesystem::path& run_dir, const std::string& topic,
              const EchoOptions& options, const SignalWatch& signals, std::ostream& out) {
  const TopicInfo& t = FindTopic(topic);
  const ObserverInfo info = JoinRun(run_dir, topic, options);
  const ObservedDds& dds = *info.dds;
  const wire::Participant participant(dds.domain_id, dds.observer_cyclone_xml);
  const std::vector<std::string> partitions = PartitionsOf(t, dds.robots, options.robot);
  const std::string name = t.name;
  if (name == wire::kWorldStateTopic) {
    return Echo(participant, wire::WorldStateTopic(participant), partitions, options,
                info.pid, signals, out);
  }
  if (name == wire::kAgentStateTopic) {
    return Echo(participant, wire::AgentStateTopic(participant), partitions, options,
                info.pid, signals, out);
  }
  if (name == wire::kCommandTopic) {
    return Echo(participant, wire::CommandTopic(participant), partitions, options,
                info.pid, signals, out);
  }
  if (name == wire::kExperienceTopic) {
    return Echo(participant, wire::ExperienceTopic(participant), partitions, options,
                info.pid, signals, out);
  }
  if (name == wire::kPolicyTopic) {
    return Echo(participant, wire::PolicyTopic(participant), partitions, options,
                info.pid, signals, out);
  }
  return Echo(participant, wire::RunControlTopic(participant), partitions, options,
              info.pid, signals, out);
}

}  // namespace swarm::orchestrator
