#include "learner/learner_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <vector>

#include "idl/entities.hpp"
#include "idl/learning_convert.hpp"
#include "idl/provenance.hpp"
#include "idl/qos_profiles.hpp"
#include "idl/run_shape.hpp"
#include "idl/world_state_filter.hpp"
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
        run_control(subscriber, run_control_topic, wire::RunControlReaderQos()),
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

// Where the run's world is, from its world_state (the world's writer only, well formed:
// idl/world_state_filter.hpp): what a restarted learner joins. Read only until it has joined,
// so a learner does not take every tick's sample for the whole run.
class WorldWatch {
 public:
  WorldWatch(const LearnerEndpoints& ep, const core::config::RunConfig& config,
             const LearnerNodeOptions& options)
      : topic_(wire::WorldStateTopic(ep.participant)),
        reader_(ep.subscriber, topic_, wire::WorldStateMonitorQos()),
        shape_(wire::MakeRunShape(config)),
        filter_(shape_, options.run_id, options.identities) {}

  // Takes what arrived; the newest sample says where the world is.
  void Take() {
    reader_.TakeAllWithInfo([&](const swarm_wire_WorldState& m, const dds_sample_info_t& info) {
      if (const std::optional<core::formation::WorldSnapshot> s =
              filter_.Accept(reader_.get(), m, info)) {
        episode_ = s->episode;
        tick_ = s->tick;
        ended_ = s->end != core::formation::EpisodeEnd::kNone;
      }
    });
  }
  bool Heard() const { return episode_ >= 0; }
  int Episode() const { return episode_; }
  int Tick() const { return tick_; }
  /// Whether the world has finished `episode` (it is past it, or its final snapshot came).
  bool Finished(int episode) const { return episode_ > episode || (episode_ == episode && ended_); }

 private:
  wire::Topic<swarm_wire_WorldState> topic_;
  wire::Reader<swarm_wire_WorldState> reader_;
  wire::RunShape shape_;  ///< outlives filter_ (declared before it)
  wire::WorldStateFilter filter_;
  int episode_{-1};
  int tick_{0};
  bool ended_{false};
};

// How long a joined episode may stay incomplete once the world has moved past it: its last
// batches were sent at the world's last tick of it (or retried by an agent whose write would
// have blocked), so what is still coming arrives well within this, also on a loaded machine;
// what never comes went to the learner's predecessor.
constexpr std::chrono::seconds kJoinedEpisodeGrace{2};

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
  // logs) for a checkpoint that does not fit. A resumed learner in sync mode (a restart, or
  // `swarm run --resume`) joins the run where its world is (Join).
  bool MaybeResume() {
    if (!options_.resume) return true;
    if (!async()) world_.emplace(ep_, config_, options_);
    const fs::path path = TrainingCheckpointPath(options_.out_dir);
    if (!fs::exists(path)) {
      spdlog::info("learner: no checkpoint in {} yet; starting afresh, at the world's episode",
                   path.parent_path().string());
      return true;
    }
    try {
      const TrainingCheckpoint c = ReadTrainingCheckpoint(path);
      CheckResumable(c.header, config_, path);
      learner_.Restore(c.models, c.progress, c.actors);
    } catch (const CheckpointError& e) {
      spdlog::error("learner: {}", e.what());
      return false;
    } catch (const std::invalid_argument& e) {
      spdlog::error("learner: {}: {}", path.string(), e.what());
      return false;
    }
    report_.resumed = true;
    report_.resumed_at_episode = learner_.NextEpisode();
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
    // The world has stopped: a joined episode it finished that is still waiting has lost its
    // missing batches for good. (One it did not finish stays unprocessed, as in any interrupted
    // run: its results are not on disk either.)
    if (world_ && joined_episode_ && learner_.NextEpisode() <= *joined_episode_ &&
        JoinedEpisodeOver()) {
      bool published = false;
      ForceJoinedEpisode(&published);
      learner_.ProcessCompleteEpisodes(&published);
      if (published) Publish(ep_, Models(learner_), options_.run_id);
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

  // A resumed learner joins the run where its world is (Learner::JoinAt): at once, whether its
  // predecessor died before its first checkpoint or after, instead of waiting for episodes that
  // were sent to the predecessor and never come again. The world's episode comes from its
  // world_state, or, if experience comes first, from the oldest batch heard (the world is inside
  // or past that episode). An episode joined in progress that stays incomplete for
  // kJoinedEpisodeGrace once the world has finished it is processed with what arrived. Returns
  // false while neither has been heard of (nothing is learned yet).
  bool Join(bool* published) {
    if (!world_) return true;
    world_->Take();
    if (!joined_episode_) {
      if (world_->Heard()) {
        JoinAt(world_->Episode(), world_->Tick() > 0, "world_state", published);
      } else if (first_batch_episode_) {
        JoinAt(*first_batch_episode_, true, "its first experience", published);
      } else {
        return false;
      }
    }
    if (learner_.NextEpisode() > *joined_episode_) {
      world_.reset();  // joined: the watch's work is done
      return true;
    }
    if (!JoinedEpisodeOver()) {
      world_moved_on_.reset();
    } else if (!world_moved_on_) {
      world_moved_on_ = Clock::now();
    } else if (Clock::now() - *world_moved_on_ >= kJoinedEpisodeGrace) {
      ForceJoinedEpisode(published);
    }
    return true;
  }

  void JoinAt(int episode, bool in_progress, const char* from, bool* published) {
    learner_.JoinAt(episode, in_progress, published);
    joined_episode_ = in_progress ? episode : -1;
    spdlog::info("learner: joined the run at episode {} ({}, {}), learning from episode {}",
                 episode, from, in_progress ? "in progress" : "at its start",
                 learner_.NextEpisode());
  }

  // Whether the world has finished the episode joined in progress: it said so, or experience of
  // a later episode is waiting.
  bool JoinedEpisodeOver() const {
    return world_->Finished(*joined_episode_) || learner_.Stalled();
  }

  // Processes the episode joined in progress with what arrived.
  void ForceJoinedEpisode(bool* published) {
    spdlog::warn("learner: episode {} joined in progress is incomplete; learning from what "
                 "arrived",
                 *joined_episode_);
    learner_.SkipTo(*joined_episode_ + 1, published);
  }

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
      if (world_ && !joined_episode_) {
        first_batch_episode_ =
            std::min(first_batch_episode_.value_or(batch.value().episode), batch.value().episode);
      }
      learner_.Receive(std::move(batch.value()));
    });
    if (!Join(&published)) return;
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
  std::optional<WorldWatch> world_;  ///< while a resumed learner joins (Join)
  std::optional<int> joined_episode_;  ///< the episode joined in progress; -1: joined between two
  std::optional<Clock::time_point> world_moved_on_;
  std::optional<int> first_batch_episode_;  ///< oldest experience heard before joining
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
