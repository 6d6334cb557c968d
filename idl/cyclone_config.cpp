#include "idl/cyclone_config.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarm::wire {

std::string MakeCycloneConfig(const CycloneConfigParams& params) {
  if (params.participants < 1 || params.participants > kMaxParticipantsPerDomain) {
    throw std::invalid_argument("MakeCycloneConfig: participants must be in [1, " +
                                std::to_string(kMaxParticipantsPerDomain) + "], got " +
                                std::to_string(params.participants));
  }
  if (params.loss_per_mille < 0 || params.loss_per_mille > 1000) {
    throw std::invalid_argument("MakeCycloneConfig: loss_per_mille must be in [0, 1000]");
  }
  if (params.index_margin < 0) {
    throw std::invalid_argument("MakeCycloneConfig: index_margin must be >= 0");
  }
  // The index is 0-based and 118 is the last usable one; the default of 9 fails at 10 processes.
  const int max_index =
      std::min(params.participants + params.index_margin, kMaxParticipantsPerDomain - 1);
  const bool large = params.participants > kLargeRunParticipants;

  std::string xml = "<CycloneDDS><Domain id=\"any\">";
  xml +=
      "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
      "<AllowMulticast>false</AllowMulticast></General>";
  xml += "<Discovery><ParticipantIndex>auto</ParticipantIndex>";
  xml += "<MaxAutoParticipantIndex>" + std::to_string(max_index) + "</MaxAutoParticipantIndex>";
  xml += "<Peers><Peer address=\"127.0.0.1\"/></Peers>";
  if (large) {
    // Fewer periodic announcements and a lease that survives a discovery storm (DDS.md).
    xml += "<SPDPInterval>5s</SPDPInterval><LeaseDuration>30s</LeaseDuration>";
  }
  xml += "</Discovery>";
  xml += "<Internal>";
  if (!large) {
    // A lost packet is repaired after the writer's next heartbeat and the reader's NACK delay
    // (100 ms each by default): 1 % loss cut a lockstep run from 2877 to 27 ticks/s and
    // neighbour states came too late; at 10 ms each it ran at 150-171 ticks/s and 3 of 4 runs
    // were byte for byte the lossless one (docs/benchmarks_faults.md).
    xml += "<HeartbeatInterval>10ms</HeartbeatInterval><NackDelay>10ms</NackDelay>";
  } else {
    // Without multicast the built-in writers heartbeat every peer; packets grow like N^2 and a
    // full delivery queue silently drops discovery samples (DDS.md, measured at N = 100).
    xml +=
        "<HeartbeatInterval>2s</HeartbeatInterval>"
        "<DeliveryQueueMaxSamples>4096</DeliveryQueueMaxSamples>"
        "<SocketReceiveBufferSize max=\"4MiB\"/>"
        "<MultipleReceiveThreads>false</MultipleReceiveThreads>";
  }
  if (params.loss_per_mille > 0) {
    // Cyclone's own fault injection (DDS.md: no netem here): drops that many outgoing packets
    // per thousand, in every process of the run.
    xml += "<Test><XmitLossiness>" + std::to_string(params.loss_per_mille) +
           "</XmitLossiness></Test>";
  }
  xml += "</Internal>";
  xml += "</Domain></CycloneDDS>";
  return xml;
}

}  // namespace swarm::wire
