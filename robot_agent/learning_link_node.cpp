#include "robot_agent/learning_link_node.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <string>
#include <utility>

#include "core/formation/learning_setup.hpp"
#include "idl/qos_profiles.hpp"
#include "learner/checkpoint.hpp"

namespace swarm::robot_agent {

namespace cf = core::formation;

ModelInbox::ModelInbox(const wire::Reader<swarm_wire_Policy>& reader, const wire::RunShape& shape,
                       std::uint64_t run_id, const std::filesystem::path& identities,
                       std::set<std::uint32_t> models)
    : reader_(reader),
      shape_(shape),
      run_id_(run_id),
      learner_(wire::IdentityFile(identities, std::string(wire::kPolicyRole))),
      models_(std::move(models)) {}

void ModelInbox::Take() {
  std::map<std::uint32_t, core::learning::QPolicySnapshot> taken;
  reader_.TakeAllWithInfo([&](const swarm_wire_Policy& m, const dds_sample_info_t& info) {
    if (m.run_id != run_id_ || !models_.contains(m.model_id)) return;
    wire::Checked<core::learning::QPolicySnapshot> s = wire::FromWire(m, shape_);
    if (!s.ok()) {
      drops_.Drop(s.rejection());
      return;
    }
    if (!learner_.Accept(reader_.get(), info.publication_handle)) {
      drops_.DropForeign(wire::kPolicyRole);
      return;
    }
    // Publication to arrival here, on one host's clock (the learner's write timestamp).
    latency_ms_sum_ += static_cast<double>(dds_time() - info.source_timestamp) * 1e-6;
    ++arrivals_;
    auto it = taken.find(m.model_id);
    if (it == taken.end() || s.value().version >= it->second.version) {
      taken.insert_or_assign(m.model_id, std::move(s.value()));
    }
  });
  for (auto& [model, snapshot] : taken) {
    newest_.insert_or_assign(model, Held{std::move(snapshot), arrivals_});
  }
}

const core::learning::QPolicySnapshot* ModelInbox::NewerThan(std::uint32_t model,
                                                             std::uint64_t seen) const {
  const auto it = newest_.find(model);
  if (it == newest_.end() || it->second.arrival <= seen) return nullptr;
  return &it->second.snapshot;
}

std::uint64_t ModelInbox::Arrival(std::uint32_t model) const {
  const auto it = newest_.find(model);
  return it == newest_.end() ? 0 : it->second.arrival;
}

void ModelInbox::Report() const {
  spdlog::info("agent process: {} model samples received, {} dropped (malformed or foreign)",
               arrivals_, drops_.Counts().Total());
  if (arrivals_ > 0) {
    spdlog::info("agent process: model broadcast latency {:.2f} ms mean over {} samples",
                 latency_ms_sum_ / static_cast<double>(arrivals_), arrivals_);
  }
}

LearningLink::LearningLink(const core::config::RunConfig& config,
                           const wire::Participant& participant,
                           const wire::Publisher& experience_publisher,
                           const std::filesystem::path& identities, int robot_id,
                           std::uint64_t run_id, bool rejoin, bool frozen, LearnedPolicy* policy)
    : config_(config),
      robot_id_(robot_id),
      run_id_(run_id),
      frozen_(frozen),
      model_(static_cast<std::uint32_t>(cf::ModelOf(config.learning, robot_id))),
      policy_(policy),
      experience_topic_(wire::ExperienceTopic(participant)),
      outbox_(robot_id, config.learning.experience_batch,
              rejoin ? static_cast<std::uint32_t>(getpid()) : 0) {
  if (!frozen) {
    experience_ = std::make_unique<wire::Writer<swarm_wire_Experience>>(
        experience_publisher, experience_topic_, wire::ExperienceQos());
    wire::DeclareIdentity(
        wire::IdentityFile(identities, wire::RobotRole("experience", robot_id)),
        experience_->get());
  }
}

std::uint32_t LearningLink::RequiredFor(int episode) const {
  const bool sync = config_.learning.mode == core::config::LearningMode::kSync;
  return sync && !frozen_ ? cf::RequiredVersion(config_.learning, episode) : 0;
}

void LearningLink::InstallFrom(const ModelInbox& inbox) {
  const core::learning::QPolicySnapshot* s = inbox.NewerThan(model_, seen_arrival_);
  if (s == nullptr) return;
  seen_arrival_ = inbox.Arrival(model_);
  if (policy_->HasModel() && s->version < policy_->Version()) return;
  policy_->Install(*s);
  ++installs_;
  if (resume_) {
    if (s->version == resume_->version) {
      policy_->Absorb(resume_->updates);
      spdlog::info("agent {}: resumed {} rank-one updates of model version {}", robot_id_,
                   resume_->updates.size(), s->version);
    } else {
      spdlog::warn("agent {}: first model is version {}, the checkpoint's is {}; its {} "
                   "rank-one updates are dropped",
                   robot_id_, s->version, resume_->version, resume_->updates.size());
    }
    resume_.reset();
  }
}

void LearningLink::ResumeWith(std::vector<core::learning::Transition> updates,
                              std::uint32_t version) {
  resume_ = Resumed{std::move(updates), version};
}

void ResumeLocalUpdates(const std::filesystem::path& checkpoint,
                        const std::vector<LearningLink*>& links) {
  learner::TrainingCheckpoint c = learner::ReadTrainingCheckpoint(checkpoint);
  if (c.actors.empty()) return;
  for (LearningLink* link : links) {
    const auto robot = static_cast<std::size_t>(link->RobotId());
    if (robot >= c.actors.size() || link->Model() >= c.models.size()) {
      throw std::invalid_argument(checkpoint.string() + ": holds " +
                                  std::to_string(c.actors.size()) + " robots' updates and " +
                                  std::to_string(c.models.size()) + " models; robot " +
                                  std::to_string(robot) + " has none");
    }
    link->ResumeWith(std::move(c.actors[robot].transitions),
                     c.models[link->Model()].latest.version);
  }
}

void LearningLink::SyncTimedOut(int episode, std::uint32_t version) {
  ++sync_timeouts_;
  spdlog::warn("agent {}: no model version {} for episode {} after {} s; acting with {}",
               robot_id_, version, episode, config_.learning.sync_timeout_s,
               policy_->HasModel() ? std::to_string(policy_->Version()) : "none");
}

void LearningLink::Collect(int episode, bool episode_over) {
  if (frozen_) return;
  outbox_.Add(episode, policy_->Version(), policy_->TakeExperience(),
              policy_->TakeCounterfactuals());
  if (episode_over) outbox_.CloseEpisode(episode, policy_->Version());
  Flush();
}

void LearningLink::Flush() {
  if (!experience_) return;
  while (!outbox_.Empty()) {
    message_.Fill(outbox_.Front(), run_id_);
    if (!experience_->TryWrite(message_.msg())) {
      ++deferred_writes_;
      return;
    }
    outbox_.Pop();
  }
}

void LearningLink::WaitForAcks(std::chrono::nanoseconds timeout) const {
  if (experience_) experience_->WaitForAcks(timeout);
}

void LearningLink::Report() const {
  spdlog::info("agent {}: {} model installs (version {}), {} sync timeouts, {} deferred "
               "experience writes, {} batches unsent",
               robot_id_, installs_, policy_->Version(), sync_timeouts_, deferred_writes_,
               outbox_.Ready());
  const LearnedPolicyStats& stats = policy_->Stats();
  spdlog::info("agent {}: {} model decisions, {} of them vetoed by the safety shield; {} steps "
               "left to consensus by the threat gate",
               robot_id_, stats.decisions, stats.shield_vetoes, stats.gate_closed);
}

}  // namespace swarm::robot_agent
