#include "idl/entities.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarm::wire {

dds_return_t CheckDds(dds_return_t ret, const char* what) {
  if (ret < 0) throw std::runtime_error(std::string(what) + ": " + dds_strretcode(ret));
  return ret;
}

Qos::Qos() : qos_(dds_create_qos()) {
  if (qos_ == nullptr) throw std::runtime_error("dds_create_qos: out of memory");
}

Qos::~Qos() {
  if (qos_ != nullptr) dds_delete_qos(qos_);
}

Qos& Qos::operator=(Qos&& other) noexcept {
  if (this != &other) {
    if (qos_ != nullptr) dds_delete_qos(qos_);
    qos_ = std::exchange(other.qos_, nullptr);
  }
  return *this;
}

Entity::~Entity() {
  // A parent deleted first already took this entity with it; Cyclone then reports
  // DDS_RETCODE_BAD_PARAMETER, which is expected and ignored.
  if (handle_ > 0) dds_delete(handle_);
}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = std::exchange(other.handle_, 0);
  }
  return *this;
}

namespace {

Qos PartitionQos(const std::vector<std::string>& partitions) {
  Qos qos;
  if (!partitions.empty()) {
    std::vector<const char*> names;
    names.reserve(partitions.size());
    for (const std::string& p : partitions) names.push_back(p.c_str());
    dds_qset_partition(qos.get(), static_cast<uint32_t>(names.size()), names.data());
  }
  return qos;
}

}  // namespace

Participant::Participant(dds_domainid_t domain_id, const std::string& config_xml)
    : domain_(config_xml.empty() ? 0
                                 : CheckDds(dds_create_domain(domain_id, config_xml.c_str()),
                                            "dds_create_domain")),
      participant_(CheckDds(dds_create_participant(domain_id, nullptr, nullptr),
                            "dds_create_participant")) {}

Publisher::Publisher(const Participant& participant, const std::vector<std::string>& partitions)
    : Entity(
          CheckDds(dds_create_publisher(participant.get(), PartitionQos(partitions).get(), nullptr),
                   "dds_create_publisher")) {}

Subscriber::Subscriber(const Participant& participant, const std::vector<std::string>& partitions)
    : Entity(CheckDds(
          dds_create_subscriber(participant.get(), PartitionQos(partitions).get(), nullptr),
          "dds_create_subscriber")) {}

void FlushWriter(dds_entity_t writer) { dds_write_flush(writer); }

namespace {

// The children of `parent`; none for an entity that cannot have any (a topic, a waitset).
std::vector<dds_entity_t> ChildrenOf(dds_entity_t parent) {
  const dds_return_t n = dds_get_children(parent, nullptr, 0);
  if (n <= 0) return {};
  std::vector<dds_entity_t> children(static_cast<std::size_t>(n));
  const dds_return_t got = dds_get_children(parent, children.data(), children.size());
  children.resize(std::min(children.size(), static_cast<std::size_t>(std::max(got, 0))));
  return children;
}

// Cyclone 0.10 has no public entity-kind query; only a writer has a publication-matched status.
bool IsWriter(dds_entity_t entity) {
  dds_publication_matched_status_t status;
  return dds_get_publication_matched_status(entity, &status) == DDS_RETCODE_OK;
}

}  // namespace

std::vector<dds_entity_t> WritersOf(const Participant& participant) {
  // Writers are the children of the participant's publishers.
  std::vector<dds_entity_t> writers;
  for (dds_entity_t child : ChildrenOf(participant.get())) {
    for (dds_entity_t grandchild : ChildrenOf(child)) {
      if (IsWriter(grandchild)) writers.push_back(grandchild);
    }
  }
  return writers;
}

std::uint32_t MatchedReaders(dds_entity_t writer) {
  dds_publication_matched_status_t status;
  CheckDds(dds_get_publication_matched_status(writer, &status), "dds_get_publication_matched");
  return status.current_count;
}

std::uint32_t MatchedWriters(dds_entity_t reader) {
  dds_subscription_matched_status_t status;
  CheckDds(dds_get_subscription_matched_status(reader, &status), "dds_get_subscription_matched");
  return status.current_count;
}

WaitSet::WaitSet(const Participant& participant)
    : waitset_(CheckDds(dds_create_waitset(participant.get()), "dds_create_waitset")) {}

void WaitSet::AttachReader(dds_entity_t reader) {
  Entity condition(
      CheckDds(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition"));
  CheckDds(dds_waitset_attach(waitset_.get(), condition.get(), condition.get()),
           "dds_waitset_attach");
  conditions_.push_back(std::move(condition));
}

void WaitSet::AttachGuard(const GuardCondition& guard) {
  CheckDds(dds_waitset_attach(waitset_.get(), guard.get(), guard.get()), "dds_waitset_attach");
}

GuardCondition::GuardCondition(const Participant& participant)
    : Entity(CheckDds(dds_create_guardcondition(participant.get()), "dds_create_guardcondition")) {}

void GuardCondition::Set() const {
  CheckDds(dds_set_guardcondition(get(), true), "dds_set_guardcondition");
}

void GuardCondition::Reset() const {
  bool was = false;
  CheckDds(dds_take_guardcondition(get(), &was), "dds_take_guardcondition");
}

DataListener::DataListener(dds_entity_t reader, Callback on_data, void* arg) : reader_(reader) {
  dds_listener_t* listener = dds_create_listener(arg);
  dds_lset_data_available(listener, on_data);
  const dds_return_t ret = dds_set_listener(reader, listener);
  dds_delete_listener(listener);
  CheckDds(ret, "dds_set_listener");
}

DataListener::~DataListener() { dds_set_listener(reader_, nullptr); }

bool WaitSet::Wait(std::chrono::nanoseconds timeout) const {
  const dds_return_t n =
      CheckDds(dds_waitset_wait(waitset_.get(), nullptr, 0, timeout.count()), "dds_waitset_wait");
  return n > 0;
}

}  // namespace swarm::wire
