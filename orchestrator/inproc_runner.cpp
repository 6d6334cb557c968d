#include "orchestrator/inproc_runner.hpp"

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/formation/layout.hpp"
#include "core/formation/learning_setup.hpp"
#include "robot_agent/experience_outbox.hpp"
#include "robot_agent/robot_agent.hpp"
#include "world_sim/run_recorder.hpp"
#include "world_sim/world.hpp"

namespace swarm::orchestrator {

namespace cf = core::formation;

namespace {

// What a DDS agent does at the end of an episode: its experience goes out through its outbox, in
// numbered batches with the last one flagged.
void HandOver(robot_agent::RobotAgent& agent, int episode, robot_agent::ExperienceOutbox* outbox,
              learner::Learner* learner) {
  const std::uint32_t version = agent.Learned()->Version();
  outbox->Add(episode, version, agent.Learned()->TakeExperience(),
              agent.Learned()->TakeCounterfactuals());
  outbox->CloseEpisode(episode, version);
  for (; !outbox->Empty(); outbox->Pop()) learner->Receive(outbox->Front());
}

}  // namespace

InprocResult RunInproc(const core::config::RunConfig& config,
                       const std::optional<std::filesystem::path>& out_dir,
                       const InprocOptions& options) {
  // No DDS participants in process: the participant limit of a DDS run does not apply.
  const core::config::ConfigIssues issues = core::config::ValidateWithoutParticipantLimit(config);
  if (!issues.empty()) {
    throw std::invalid_argument("RunInproc: invalid config: " + core::config::ToString(issues[0]));
  }
  const core::config::ScenarioConfig& scenario = config.scenario;
  const bool learned = core::config::IsLearned(config.run.policy);
  const bool frozen = learned && !options.frozen_models.empty();
  world_sim::World world(scenario, config.run.seed, options.run_id);
  const int n = world.Layout().robot_count;
  // One layout for every agent, as an agent process shares one among its robots: the run in
  // one process is the DDS run's baseline, so it gets the same memory layout.
  const auto layout =
      std::make_shared<const core::formation::ScenarioLayout>(core::formation::BuildLayout(scenario));
  std::vector<robot_agent::RobotAgent> agents;
  agents.reserve(n);
  for (int i = 0; i < n; ++i) {
    agents.emplace_back(scenario, layout, i,
                        robot_agent::MakePolicy(config.run.policy, config, frozen), config.run.seed);
  }
  std::optional<learner::Learner> learner;
  std::vector<robot_agent::ExperienceOutbox> outboxes;
  if (learned && !frozen) {
    learner.emplace(config);
    if (options.resume) {
      learner->Restore(options.resume->models, options.resume->progress, options.resume->actors);
    }
    for (int i = 0; i < n; ++i) outboxes.emplace_back(i, config.learning.experience_batch);
  }
  if (frozen) {
    const int models = cf::NumModels(config.learning, scenario);
    if (static_cast<int>(options.frozen_models.size()) != models) {
      throw std::invalid_argument("RunInproc: " + std::to_string(options.frozen_models.size()) +
                                  " frozen models for a run with " + std::to_string(models));
    }
    for (int i = 0; i < n; ++i) {
      agents[i].Learned()->Install(
          options.frozen_models[static_cast<std::size_t>(cf::ModelOf(config.learning, i))]);
    }
  }
  world_sim::RecorderFiles files;
  std::optional<world_sim::CsvAppender> episode_times;
  if (out_dir) {
    std::filesystem::create_directories(*out_dir / "logs");
    if (options.write_trajectories) files.trajectories = *out_dir / "trajectories.csv";
    if (options.write_episodes) files.episodes = *out_dir / "episodes.csv";
    if (options.write_trajectories && learned) files.decisions = *out_dir / "decisions.csv";
    files.append = options.append;
    episode_times.emplace(*out_dir / "logs" / "episode_times.csv", world_sim::kEpisodeTimesHeader,
                          options.append);
  }
  world_sim::RunRecorder recorder(scenario, files);

  const auto start = std::chrono::steady_clock::now();
  std::vector<cf::AgentState> states(n);
  std::vector<cf::AgentState> inbox;
  std::vector<cf::Command> commands(n);
  bool interrupted = false;
  for (int episode = options.first_episode; episode < config.run.episodes && !interrupted;
       ++episode) {
    if (learner) {
      for (robot_agent::RobotAgent& a : agents) {
        const core::learning::QPolicySnapshot& m = learner->Model(learner->ModelOf(a.RobotId()));
        if (!a.Learned()->HasModel() || a.Learned()->Version() != m.version) a.Learned()->Install(m);
      }
      // A resumed run's agents continue with the posteriors they had updated themselves.
      if (options.resume && episode == options.first_episode) {
        for (std::size_t i = 0; i < options.resume->actors.size(); ++i) {
          agents[i].Learned()->Absorb(options.resume->actors[i].transitions);
        }
      }
    }
    world.ResetEpisode(episode);
    recorder.Record(world.Snapshot());
    if (options.on_snapshot) options.on_snapshot(world.Snapshot());
    while (!world.EpisodeDone()) {
      if (options.should_stop && options.should_stop()) {
        interrupted = true;
        break;
      }
      const cf::WorldSnapshot& snapshot = world.Snapshot();
      // Every agent publishes agent_state(k) first, then reads only its in-neighbours' states,
      // exactly as over DDS; robots in ascending id order.
      for (int i = 0; i < n; ++i) states[i] = robot_agent::AgentStateFromSnapshot(snapshot, i);
      for (int i = 0; i < n; ++i) {
        inbox.clear();
        for (int j : agents[i].InNeighbours()) inbox.push_back(states[j]);
        commands[i] = agents[i].Act(snapshot, inbox);
      }
      recorder.RecordCommands(commands);
      world.Step(commands);
      recorder.Record(world.Snapshot());
      if (options.on_snapshot) options.on_snapshot(world.Snapshot());
    }
    // An interrupted episode is not recorded: only finished episodes reach the files.
    if (interrupted) break;
    for (robot_agent::RobotAgent& a : agents) a.EndEpisode(world.Snapshot());
    if (learner) {
      for (int i = 0; i < n; ++i) HandOver(agents[i], episode, &outboxes[i], &*learner);
      bool published = false;
      learner->ProcessCompleteEpisodes(&published);
      if (options.after_episode) options.after_episode(*learner);
    }
    if (options.on_episode) options.on_episode(recorder.LastEpisode());
    if (episode_times) {
      const std::chrono::duration<double> t = std::chrono::steady_clock::now() - start;
      episode_times->Append(world_sim::EpisodeTimeRow(episode, t.count()) + '\n');
    }
  }
  if (learner && options.at_end) options.at_end(*learner);
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  InprocResult result{recorder.Metrics(), wall.count(), std::nullopt, 0, interrupted};
  if (learner) {
    result.learner = learner->Stats();
    result.final_version = learner->Model(0).version;
  }
  return result;
}

}  // namespace swarm::orchestrator
