#include "idl/qos_profiles.hpp"

namespace swarm::wire {

namespace {

// A writer blocks at most this long when its history is full of unacknowledged samples; long
// enough to ride out a repair, short enough that a stuck peer is reported rather than hung on.
constexpr dds_duration_t kMaxBlocking = DDS_MSECS(500);

Qos Reliable(dds_history_kind_t history, int depth, dds_durability_kind_t durability) {
  Qos qos;
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, kMaxBlocking);
  dds_qset_history(qos.get(), history, depth);
  dds_qset_durability(qos.get(), durability);
  // Samples of one writer are delivered in write order (the lockstep relies on it).
  dds_qset_destination_order(qos.get(), DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP);
  return qos;
}

}  // namespace

Qos WorldStateQos() { return Reliable(DDS_HISTORY_KEEP_LAST, 2, DDS_DURABILITY_VOLATILE); }

Qos WorldStateMonitorQos() {
  Qos qos;
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_durability(qos.get(), DDS_DURABILITY_VOLATILE);
  dds_qset_destination_order(qos.get(), DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP);
  return qos;
}

Qos AgentStateQos() { return Reliable(DDS_HISTORY_KEEP_LAST, 2, DDS_DURABILITY_VOLATILE); }

Qos CommandQos() { return Reliable(DDS_HISTORY_KEEP_LAST, 2, DDS_DURABILITY_VOLATILE); }

Qos ExperienceQos() {
  Qos qos = Reliable(DDS_HISTORY_KEEP_ALL, 0, DDS_DURABILITY_VOLATILE);
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, 0);  // never block the tick
  return qos;
}

Qos PolicyQos() { return Reliable(DDS_HISTORY_KEEP_LAST, 1, DDS_DURABILITY_TRANSIENT_LOCAL); }

// A reader of a transient-local topic keeps this many samples per instance while its writer keeps
// 1 (qos_profiles.hpp, PolicyReaderQos and RunControlReaderQos): outsiders' samples, refused only
// when taken, must not push the genuine one out before its first take.
constexpr int kTransientLocalReaderDepth = 16;

Qos PolicyReaderQos() {
  return Reliable(DDS_HISTORY_KEEP_LAST, kTransientLocalReaderDepth,
                  DDS_DURABILITY_TRANSIENT_LOCAL);
}

Qos RunControlQos() { return Reliable(DDS_HISTORY_KEEP_LAST, 1, DDS_DURABILITY_TRANSIENT_LOCAL); }

Qos RunControlReaderQos() {
  return Reliable(DDS_HISTORY_KEEP_LAST, kTransientLocalReaderDepth,
                  DDS_DURABILITY_TRANSIENT_LOCAL);
}

}  // namespace swarm::wire
