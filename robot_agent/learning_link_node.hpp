#pragma once
/// The learner traffic of the robots of one swarm-agent process (robot_agent/agent_host_node.hpp):
/// models in through one shared swarm/policy reader (ModelInbox), experience out through each
/// robot's own swarm/experience writer (LearningLink).
///
/// Learning (learner/learner.hpp): a robot acts with the newest model version it holds. In sync
/// mode it waits at the start of episode e until it holds version RequiredVersion(e) (at most
/// learning.sync_timeout_s; the world waits for tick-0 commands as long), so the run is
/// reproducible. In async mode it installs whatever arrives, at any tick. Transitions go out in
/// batches through an ExperienceOutbox; a write that would block is retried on later ticks.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "core/config/run_config.hpp"
#include "core/learning/q_policy_snapshot.hpp"
#include "idl/entities.hpp"
#include "idl/learning_convert.hpp"
#include "idl/provenance.hpp"
#include "idl/run_shape.hpp"
#include "robot_agent/experience_outbox.hpp"
#include "robot_agent/learned_policy.hpp"
#include "swarm.h"

namespace swarm::robot_agent {

/// The newest model of each model id the process's robots use, from the process's one policy
/// reader (a shared model is deserialised once per process, not once per robot). A model that
/// does not fit the run (FromWire, idl/run_shape.hpp) or does not come from the run's learner
/// (the `policy` identity, idl/provenance.hpp) is dropped and counted by reason: nothing is
/// installed from it, and its version never outranks the learner's.
class ModelInbox {
 public:
  /// `reader` and `shape` must outlive the inbox.
  ModelInbox(const wire::Reader<swarm_wire_Policy>& reader, const wire::RunShape& shape,
             std::uint64_t run_id, const std::filesystem::path& identities,
             std::set<std::uint32_t> models);

  /// Takes what arrived; keeps, per model, the newest version of the samples taken.
  void Take();

  /// The newest model `model` that arrived after arrival number `seen` (0: any), or nullptr.
  /// Each model taken gets the next arrival number (Arrival()).
  const core::learning::QPolicySnapshot* NewerThan(std::uint32_t model, std::uint64_t seen) const;
  /// Arrival number of the model NewerThan returned last for `model` (0 if none).
  std::uint64_t Arrival(std::uint32_t model) const;

  /// Model samples dropped so far, by reason.
  const runfiles::DropCounts& Drops() const { return drops_.Counts(); }

  void Report() const;

 private:
  struct Held {
    core::learning::QPolicySnapshot snapshot;
    std::uint64_t arrival{0};
  };
  const wire::Reader<swarm_wire_Policy>& reader_;
  const wire::RunShape& shape_;
  std::uint64_t run_id_;
  wire::TrustedWriter learner_;
  std::set<std::uint32_t> models_;
  std::map<std::uint32_t, Held> newest_;
  std::uint64_t arrivals_{0};
  wire::SampleDrops drops_{"agent process", "policy"};
  double latency_ms_sum_{0.0};
};

/// One robot's side of the learning traffic: which model it plays, installing it from the
/// process's ModelInbox, and its experience writer and outbox.
class LearningLink {
 public:
  /// `experience_publisher`: the default-partition publisher of the robot's process; no
  /// experience writer when frozen (swarm eval). Declares the experience writer's identity
  /// (`experience_<robot_id>`, idl/provenance.hpp) before anything is written.
  LearningLink(const core::config::RunConfig& config, const wire::Participant& participant,
               const wire::Publisher& experience_publisher,
               const std::filesystem::path& identities, int robot_id, std::uint64_t run_id,
               bool rejoin, bool frozen, LearnedPolicy* policy);

  std::uint32_t Model() const { return model_; }
  /// The version this robot must hold for `episode` (0 when nothing must be waited for).
  std::uint32_t RequiredFor(int episode) const;
  bool Holds(std::uint32_t version) const {
    return policy_->HasModel() && policy_->Version() >= version;
  }

  /// Installs the newest model of this robot that arrived since its last install, unless it is
  /// older than the one it holds.
  void InstallFrom(const ModelInbox& inbox);
  /// A resumed run: `updates` (this robot's learner::ActorUpdates from the run's training
  /// checkpoint) are absorbed right after the robot's first install, which must be of model
  /// `version` (the checkpoint's; another is logged and the updates dropped).
  void ResumeWith(std::vector<core::learning::Transition> updates, std::uint32_t version);
  int RobotId() const { return robot_id_; }

  /// The robot gave up waiting for `version` (sync mode): counted and logged.
  void SyncTimedOut(int episode, std::uint32_t version);

  /// Moves the policy's new transitions to the outbox; closes the episode on its final snapshot.
  void Collect(int episode, bool episode_over);
  /// Sends what the writer takes without blocking.
  void Flush();
  bool Drained() const { return outbox_.Empty(); }
  /// Waits (at most `timeout`) until the learner acknowledged what was sent.
  void WaitForAcks(std::chrono::nanoseconds timeout) const;

  void Report() const;

 private:
  const core::config::RunConfig& config_;
  int robot_id_;
  std::uint64_t run_id_;
  bool frozen_;
  std::uint32_t model_;
  LearnedPolicy* policy_;
  wire::Topic<swarm_wire_Experience> experience_topic_;
  std::unique_ptr<wire::Writer<swarm_wire_Experience>> experience_;
  ExperienceOutbox outbox_;
  wire::ExperienceMessage message_;
  std::uint64_t seen_arrival_{0};
  std::uint64_t installs_{0};
  std::uint64_t sync_timeouts_{0};
  std::uint64_t deferred_writes_{0};
  struct Resumed {
    std::vector<core::learning::Transition> updates;
    std::uint32_t version{0};
  };
  std::optional<Resumed> resume_;
};

/// A resumed run's agent process (not a restarted one, which lost its robots' updates): hands
/// each link its robot's updates from the run's training checkpoint `checkpoint`
/// (learner/checkpoint.hpp; one of format 4 and older holds none). Throws
/// learner::CheckpointError naming the file, std::invalid_argument for a checkpoint of another
/// robot count.
void ResumeLocalUpdates(const std::filesystem::path& checkpoint,
                        const std::vector<LearningLink*>& links);

}  // namespace swarm::robot_agent
