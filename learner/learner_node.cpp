#include "learner/learner_node.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <vector>

#include "idl/entities.hpp"
#include "idl/learning_convert.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/run_shape.hpp"
#include "learner/checkpoint.hpp"
#include "learner/learner.hpp"
#include "learner/learner_report.hpp"
#include "learner/save_checkpoints.hpp"

namespace swarm::learner {

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

// Declares the policy writer as the run's learner (idl/provenance.hpp) before it publishes.
struct LearnerEndpoints {
  LearnerEndpoints(int domain_id, const fs::path& identities)
      : participant(domain_id),
        experience_topic(wire::ExperienceTopic(participant)),
        policy_topic(wire::PolicyTopic(participant)),
        run_control_topic(wire::RunControlTopic(participant)),
        publisher(participant, {}),
        subscriber(participant, {}),
        experience(subscriber, experience_topic, wire::ExperienceQos()),
        run_control(subscriber, run_control_topic, wire::RunControlQos()),
        policy(publisher, policy_topic, wire::PolicyQos()),
        waitset(participant) {
    waitset.AttachReader(experience.get());
    waitset.AttachReader(run_control.get());
    wire::DeclareIdentity(wire::IdentityFile(identities, std::string(wire::kPolicyRole)),
                          policy.get());
  }
  wire::Participant participant;
  wire::Topic<swarm_wire_Experience> experience_topic;
  wire::Topic<swarm_wire_Policy> policy_topic;
  wire::Topic<swarm_wire_RunControl> run_control_topic;
  wire::Publisher publisher;
  wire::Subscriber subscriber;
  wire::Reader<swarm_wire_Experience> experience;
  wire::Reader<swarm_wire_RunControl> run_control;
  wire::Writer<swarm_wire_Policy> policy;
  wire::WaitSet waitset;
};

void Publish(const LearnerEndpoints& ep, const std::vector<core::learning::QPolicySnapshot>& models,
             std::uint64_t run_id) {
  wire::PolicyMessage message;
  for (std::size_t m = 0; m < models.size(); ++m) {
    message.Fill(models[m], static_cast<std::uint32_t>(m), run_id);
    ep.policy.Write(message.msg());
  }
}

std::vector<core::learning::QPolicySnapshot> Models(const Learner& learner) {
  std::vector<core::learning::QPolicySnapshot> out;
  for (int m = 0; m < learner.NumModels(); ++m) out.push_back(learner.Model(m));
  return out;
}

int Serve(const core::config::RunConfig& config, const LearnerNodeOptions& options) {
  PolicyCheckpoint checkpoint;
  try {
    checkpoint = ReadPolicyCheckpoint(options.serve);
    CheckCompatible(checkpoint.header, config, options.serve);
  } catch (const CheckpointError& e) {
    spdlog::error("learner: {}", e.what());
    return 2;
  }
  LearnerEndpoints ep(options.domain_id, options.identities);
  Publish(ep, checkpoint.models, options.run_id);
  spdlog::info("learner: serving {} frozen model(s) from {} (trained {} episodes)",
               checkpoint.models.size(), options.serve.string(), checkpoint.header.episodes);
  wire::RunControlWatch control(ep.run_control, options.run_id, options.identities);
  while (!control.StopReceived()) ep.waitset.Wait(std::chrono::milliseconds(200));
  return 0;
}

// The training loop's state between two passes.
class TrainingLoop {
 public:
  TrainingLoop(const core::config::RunConfig& config, const LearnerNodeOptions& options)
      : config_(config),
        options_(options),
        shape_(wire::MakeRunShape(config)),
        learner_(config),
        ep_(options.domain_id, options.identities),
        control_(ep_.run_control, options.run_id, options.identities),
        agents_(options.identities, "experience", shape_.robots) {
    report_.models = learner_.NumModels();
    report_.run_id = options.run_id;
  }

  // Restores from the run's training checkpoint if asked and one exists. Returns false (and
  // logs) for a checkpoint that does not fit.
  bool MaybeResume() {
    const fs::path path = TrainingCheckpointPath(options_.out_dir);
    if (!options_.resume || !fs::exists(path)) return true;
    try {
      const TrainingCheckpoint c = ReadTrainingCheckpoint(path);
      CheckResumable(c.header, config_, path);
      learner_.Restore(c.models, c.progress);
    } catch (const CheckpointError& e) {
      spdlog::error("learner: {}", e.what());
      return false;
    } catch (const std::invalid_argument& e) {
      spdlog::error("learner: {}: {}", path.string(), e.what());
      return false;
    }
    report_.resumed = true;
    report_.resumed_at_episode = learner_.NextEpisode();
    awaiting_first_batch_ = true;
    last_checkpoint_episodes_ = learner_.Stats().episodes_processed;
    spdlog::info("learner: resumed from {} at episode {} (model version {})", path.string(),
                 learner_.NextEpisode(), learner_.Model(0).version);
    return true;
  }

  int Run() {
    Publish(ep_, Models(learner_), options_.run_id);
    spdlog::info("learner: {} model(s), {} mode, publishing version {}", learner_.NumModels(),
                 core::config::LearningModeName(config_.learning.mode), learner_.Model(0).version);
    for (;;) {
      ep_.waitset.Wait(std::chrono::milliseconds(async() ? 1 : 20));
      if (control_.StopReceived()) break;
      Pass();
    }
    // The last episode's experience may still be on its way: drain briefly.
    const auto drain_until = Clock::now() + std::chrono::seconds(1);
    while (Clock::now() < drain_until) {
      ep_.waitset.Wait(std::chrono::milliseconds(50));
      Pass();
    }
    SaveCheckpoints();
    report_.stats = learner_.Stats();
    report_.final_version = learner_.Model(0).version;
    report_.dropped_by_reason = drops_.Counts();
    report_.dropped_by_reason[runfiles::DropReason::kForeign] += control_.Refused();
    report_.dropped_samples = report_.dropped_by_reason.Total();
    WriteLearnerReport(report_, options_.out_dir / "logs" / "learner_stats.json");
    spdlog::info("learner: done: {} transitions, {} train steps, {} episodes, version {}, {} "
                 "incomplete episodes, {} dropped samples",
                 report_.stats.transitions, report_.stats.train_steps,
                 report_.stats.episodes_processed, report_.final_version,
                 report_.stats.incomplete_episodes, report_.dropped_samples);
    return 0;
  }

 private:
  bool async() const { return config_.learning.mode == core::config::LearningMode::kAsync; }

  // One pass: take what arrived, learn what can be learned, publish, checkpoint.
  void Pass() {
    bool published = false;
    // The edge: a batch reaches the Learner only when it fits the run (shape, ranges: so it
    // cannot throw there) and comes from its robot's own agent writer.
    ep_.experience.TakeAllWithInfo([&](const swarm_wire_Experience& m,
                                       const dds_sample_info_t& info) {
      if (m.run_id != options_.run_id) return;
      wire::Checked<core::formation::ExperienceBatch> batch = wire::FromWire(m, shape_);
      if (!batch.ok()) {
        drops_.Drop(batch.rejection());
        return;
      }
      if (!agents_.Accept(ep_.experience.get(), m.robot_id, info.publication_handle)) {
        drops_.DropForeign(wire::RobotRole("experience", static_cast<int>(m.robot_id)));
        return;
      }
      if (awaiting_first_batch_ && !async()) {
        learner_.SkipTo(batch.value().episode, &published);
        awaiting_first_batch_ = false;
      }
      learner_.Receive(std::move(batch.value()));
    });
    if (async()) {
      // Train in short slices so experience and STOP keep being read.
      const auto slice_end = Clock::now() + std::chrono::milliseconds(50);
      while (Clock::now() < slice_end) {
        const std::int64_t before = learner_.Stats().train_steps;
        published |= learner_.TrainAsync(8);
        if (learner_.Stats().train_steps == before) break;  // the budget is spent
      }
    } else {
      learner_.ProcessCompleteEpisodes(&published);
      ForceStalledEpisode(&published);
    }
    if (published) Publish(ep_, Models(learner_), options_.run_id);
    const std::int64_t episodes = learner_.Stats().episodes_processed;
    if (episodes - last_checkpoint_episodes_ >= config_.learning.checkpoint_every_episodes) {
      SaveCheckpoints();
      last_checkpoint_episodes_ = episodes;
      const LearnerStats& s = learner_.Stats();
      spdlog::info("learner: checkpoint after {} episodes: {} transitions, {} train steps, "
                   "version {}",
                   episodes, s.transitions, s.train_steps, learner_.Model(0).version);
    }
  }

  // Both checkpoints of the run. One that cannot be written ends the process as one that cannot
  // write its results (save_checkpoints.hpp): training on without checkpoints would lose what it
  // learns, and a run must not end well without them.
  void SaveCheckpoints() {
    SaveRunCheckpoints(options_.out_dir, config_, learner_);
    ++report_.checkpoints;
  }

  // Sync: an episode that stays incomplete while later ones arrive has lost a robot.
  void ForceStalledEpisode(bool* published) {
    if (!learner_.Stalled()) {
      stalled_since_.reset();
      return;
    }
    if (!stalled_since_) stalled_since_ = Clock::now();
    const std::chrono::duration<double> waited = Clock::now() - *stalled_since_;
    if (waited.count() < config_.learning.sync_timeout_s) return;
    spdlog::warn("learner: episode {} incomplete after {:.1f} s; learning from what arrived",
                 learner_.NextEpisode(), waited.count());
    learner_.ForceOldestEpisode(published);
    learner_.ProcessCompleteEpisodes(published);
    stalled_since_.reset();
  }

  const core::config::RunConfig& config_;
  const LearnerNodeOptions& options_;
  const wire::RunShape shape_;  ///< what every experience sample must fit
  Learner learner_;
  LearnerEndpoints ep_;
  wire::RunControlWatch control_;
  wire::TrustedRobotWriters agents_;  ///< robot i's experience: agent i's writer only
  wire::SampleDrops drops_{"learner", "experience"};
  LearnerReport report_;
  bool awaiting_first_batch_{false};
  std::int64_t last_checkpoint_episodes_{0};
  std::optional<Clock::time_point> stalled_since_;
};

}  // namespace

int RunLearnerNode(const core::config::RunConfig& config, const LearnerNodeOptions& options) {
  if (!options.serve.empty()) return Serve(config, options);
  TrainingLoop loop(config, options);
  if (!loop.MaybeResume()) return 2;
  return loop.Run();
}

}  // namespace swarm::learner
