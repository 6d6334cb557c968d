#pragma once
/// RAII layer over the Cyclone DDS 0.10 C API (STYLE.md principle 13: all DDS entities at the
/// edge, QoS spelled out). Every type owns exactly one dds_entity_t (or dds_qos_t) and deletes it
/// on destruction; they are move-only. A failed Cyclone call throws std::runtime_error naming the
/// call and Cyclone's error text, so main() can report it and exit.
///
/// Lifetime: deleting a participant deletes everything under it, and deleting an entity twice
/// is harmless in Cyclone (the second call returns an error that is ignored), so members may be
/// declared in any order; declaring the participant first keeps the natural order anyway.

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace swarm::wire {

/// Throws std::runtime_error("<what>: <Cyclone error text>") when ret < 0; returns ret otherwise.
dds_return_t CheckDds(dds_return_t ret, const char* what);

/// A dds_qos_t owned by value. Build profiles with the functions in qos_profiles.hpp.
class Qos {
 public:
  Qos();
  ~Qos();
  Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}
  Qos& operator=(Qos&& other) noexcept;
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

/// Base of every owned entity: a handle > 0, or 0 once moved from.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity();
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  dds_entity_t get() const { return handle_; }

 private:
  dds_entity_t handle_{0};
};

/// A domain participant. The Cyclone configuration comes from CYCLONEDDS_URI (set by the
/// orchestrator for every child) unless `config_xml` is given, in which case the domain is
/// created explicitly from that text first (used by the orchestrator itself).
class Participant {
 public:
  explicit Participant(dds_domainid_t domain_id, const std::string& config_xml = "");
  dds_entity_t get() const { return participant_.get(); }

 private:
  Entity domain_;  // explicit domain when config_xml was given (declared first: lives longer)
  Entity participant_;
};

/// A publisher or subscriber restricted to `partitions` (empty = the default partition "").
/// Partitions are how the neighbour exchange is restricted to graph neighbours (robot_agent/robot_link_node.hpp).
class Publisher : public Entity {
 public:
  Publisher(const Participant& participant, const std::vector<std::string>& partitions);
};
class Subscriber : public Entity {
 public:
  Subscriber(const Participant& participant, const std::vector<std::string>& partitions);
};

/// A topic of IDL type T (T is the idlc-generated C struct, `desc` its descriptor).
template <typename T>
class Topic : public Entity {
 public:
  Topic(const Participant& participant, const char* name, const dds_topic_descriptor_t* desc,
        const Qos& qos)
      : Entity(CheckDds(dds_create_topic(participant.get(), desc, name, qos.get(), nullptr),
                        "dds_create_topic")) {}
};

/// Matched-endpoint count of a writer (remote readers) or a reader (remote writers).
std::uint32_t MatchedReaders(dds_entity_t writer);
std::uint32_t MatchedWriters(dds_entity_t reader);

/// Sends the writes that batching (idl/cyclone_config.hpp, WithBatchedWrites) keeps in
/// `writer`'s message (Cyclone 0.10 reports nothing back; an invalid writer is ignored).
void FlushWriter(dds_entity_t writer);
/// Every writer of `participant` (under any of its publishers), as they are now.
std::vector<dds_entity_t> WritersOf(const Participant& participant);

/// A typed data writer.
template <typename T>
class Writer : public Entity {
 public:
  Writer(const Publisher& publisher, const Topic<T>& topic, const Qos& qos)
      : Entity(CheckDds(dds_create_writer(publisher.get(), topic.get(), qos.get(), nullptr),
                        "dds_create_writer")) {}
  /// Publishes one sample (blocks at most the reliability max_blocking_time of the QoS).
  void Write(const T& sample) const { CheckDds(dds_write(get(), &sample), "dds_write"); }
  /// Publishes one sample unless the writer would have to wait (a full history with a zero
  /// blocking time): then returns false and nothing was written. Throws on other errors.
  bool TryWrite(const T& sample) const {
    const dds_return_t ret = dds_write(get(), &sample);
    if (ret == DDS_RETCODE_TIMEOUT) return false;
    CheckDds(ret, "dds_write");
    return true;
  }
  /// Remote readers currently matched (publication-matched status).
  std::uint32_t Matched() const { return MatchedReaders(get()); }
  /// Waits until every matched reader acknowledged all samples, at most `timeout`.
  bool WaitForAcks(std::chrono::nanoseconds timeout) const {
    return dds_wait_for_acks(get(), timeout.count()) == DDS_RETCODE_OK;
  }
};

/// Returns the loan of `count` taken samples when it goes out of scope (also by an exception).
struct LoanReturn {
  dds_entity_t reader;
  void** samples;
  dds_return_t count;
  LoanReturn(dds_entity_t r, void** s, dds_return_t n) : reader(r), samples(s), count(n) {}
  ~LoanReturn() {
    if (count > 0) dds_return_loan(reader, samples, count);
  }
  LoanReturn(const LoanReturn&) = delete;
  LoanReturn& operator=(const LoanReturn&) = delete;
};

/// A typed data reader. Samples are taken as loans and handed to a callback, then returned.
template <typename T>
class Reader : public Entity {
 public:
  Reader(const Subscriber& subscriber, const Topic<T>& topic, const Qos& qos)
      : Entity(CheckDds(dds_create_reader(subscriber.get(), topic.get(), qos.get(), nullptr),
                        "dds_create_reader")) {}

  /// Takes every available sample and calls on_sample(const T&) for each valid one, in arrival
  /// order. Returns the number of valid samples.
  template <typename F>
  int TakeAll(F&& on_sample) const {
    return TakeAllWithInfo([&](const T& sample, const dds_sample_info_t&) { on_sample(sample); });
  }

  /// As TakeAll, with the sample info too: on_sample(const T&, const dds_sample_info_t&) (e.g.
  /// the writer's source_timestamp, for latencies on one host). If on_sample throws, the loan of
  /// the batch being handed out is still returned, and the exception propagates.
  template <typename F>
  int TakeAllWithInfo(F&& on_sample) const {
    constexpr int kBatch = 64;
    int valid = 0;
    for (;;) {
      void* samples[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = CheckDds(dds_take(get(), samples, infos, kBatch, kBatch), "dds_take");
      const LoanReturn loan{get(), samples, n};
      for (int i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          on_sample(*static_cast<const T*>(samples[i]), infos[i]);
          ++valid;
        }
      }
      if (n < kBatch) return valid;
    }
  }
  /// Remote writers currently matched (subscription-matched status).
  std::uint32_t Matched() const { return MatchedWriters(get()); }
};

/// A guard condition: a flag any thread may raise (Set) that wakes the waitsets it is attached
/// to until it is lowered again (Reset). Raising it is sticky, so a Set between a waiter's last
/// look and its wait is not lost.
class GuardCondition : public Entity {
 public:
  explicit GuardCondition(const Participant& participant);
  void Set() const;
  void Reset() const;
};

/// Calls on_data(reader, arg) on the thread that hands `reader` a sample (Cyclone's receive
/// thread for a remote writer, the writing thread for a writer of the same process), from
/// construction to destruction; the destructor waits for a call in progress to return. The
/// callback runs inside Cyclone (a C caller): it must not throw, and must not wait for
/// anything only that thread delivers.
class DataListener {
 public:
  using Callback = void (*)(dds_entity_t reader, void* arg);
  DataListener(dds_entity_t reader, Callback on_data, void* arg);
  ~DataListener();
  DataListener(const DataListener&) = delete;
  DataListener& operator=(const DataListener&) = delete;

 private:
  dds_entity_t reader_;
};

/// A waitset with one read condition (any sample state) per attached reader.
class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);
  /// Wakes the waitset whenever `reader` has data.
  void AttachReader(dds_entity_t reader);
  /// Wakes the waitset while `guard` is raised (the guard must outlive the waitset).
  void AttachGuard(const GuardCondition& guard);
  /// Blocks until some attached reader has data or `timeout` passes. Returns true on data.
  bool Wait(std::chrono::nanoseconds timeout) const;

 private:
  Entity waitset_;
  std::vector<Entity> conditions_;
};

}  // namespace swarm::wire
