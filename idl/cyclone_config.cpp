#include "idl/cyclone_config.hpp"

#include <algorithm>
#include <stdexcept>

namespace swarm::wire {

namespace {

bool IsLoopback(const std::string& address) { return address.rfind("127.", 0) == 0; }

std::string FileUri(const std::filesystem::path& p) { return "file:" + p.string(); }

std::string PluginLibrary(const std::string& file, const char* init, const char* finalize) {
  return "<Library path=\"" + (SecurityPluginDir() / file).string() + "\" initFunction=\"" +
         init + "\" finalizeFunction=\"" + finalize + "\"/>";
}

// The Security element of one process (Cyclone's builtin plugins, loaded by full path).
std::string SecurityXml(const SecurityFiles& f) {
  if (SecurityPluginDir().empty()) {
    throw std::runtime_error(
        "DDS Security was asked for, but Cyclone's security plugins were not found when "
        "bnl-swarm was configured (Debian: libddsc0debian)");
  }
  std::string x = "<Security><Authentication>";
  x += PluginLibrary("libdds_security_auth.so", "init_authentication", "finalize_authentication");
  x += "<IdentityCA>" + FileUri(f.identity_ca) + "</IdentityCA>";
  x += "<IdentityCertificate>" + FileUri(f.identity_certificate) + "</IdentityCertificate>";
  x += "<PrivateKey>" + FileUri(f.private_key) + "</PrivateKey>";
  x += "</Authentication><Cryptographic>";
  x += PluginLibrary("libdds_security_crypto.so", "init_crypto", "finalize_crypto");
  x += "</Cryptographic><AccessControl>";
  x += PluginLibrary("libdds_security_ac.so", "init_access_control", "finalize_access_control");
  x += "<PermissionsCA>" + FileUri(f.permissions_ca) + "</PermissionsCA>";
  x += "<Governance>" + FileUri(f.governance) + "</Governance>";
  x += "<Permissions>" + FileUri(f.permissions) + "</Permissions>";
  x += "</AccessControl></Security>";
  return x;
}

}  // namespace

std::filesystem::path SecurityPluginDir() { return BNL_DDS_SECURITY_DIR; }

std::string MakeCycloneConfig(const CycloneConfigParams& params) {
  if (params.participants < 1 || params.participants > kMaxParticipantsPerDomain) {
    throw std::invalid_argument("MakeCycloneConfig: participants must be in [1, " +
                                std::to_string(kMaxParticipantsPerDomain) + "], got " +
                                std::to_string(params.participants));
  }
  if (params.loss_per_mille < 0 || params.loss_per_mille > 1000) {
    throw std::invalid_argument("MakeCycloneConfig: loss_per_mille must be in [0, 1000]");
  }
  if (params.interface_address.empty() || params.peers.empty()) {
    throw std::invalid_argument("MakeCycloneConfig: needs an interface address and peers");
  }
  if (params.index_margin < 0) {
    throw std::invalid_argument("MakeCycloneConfig: index_margin must be >= 0");
  }
  // The index is 0-based and 118 is the last usable one; the default of 9 fails at 10 processes.
  const int max_index =
      std::min(params.participants + params.index_margin, kMaxParticipantsPerDomain - 1);
  const bool large = params.participants > kLargeRunParticipants;

  std::string xml = "<CycloneDDS><Domain id=\"any\">";
  xml += "<General><Interfaces><NetworkInterface address=\"" + params.interface_address +
         "\"/></Interfaces><AllowMulticast>false</AllowMulticast>";
  if (IsLoopback(params.interface_address)) {
    // Loopback carries 64 KiB datagrams: a world_state of 1024 robots (about 80 kB) went out
    // in 60 fragments of the default 1344 B to every reader, a burst of commands one message
    // per 14.7 kB; now 2 fragments and 4 times fewer messages (docs/benchmarks.md, "The
    // transport"). Between hosts the defaults stay below a 1500-byte MTU.
    xml += "<MaxMessageSize>" + std::to_string(kLoopbackMessageBytes) +
           "B</MaxMessageSize><FragmentSize>" + std::to_string(kLoopbackFragmentBytes) +
           "B</FragmentSize>";
  }
  xml += "</General>";
  xml += "<Discovery><ParticipantIndex>auto</ParticipantIndex>";
  xml += "<MaxAutoParticipantIndex>" + std::to_string(max_index) + "</MaxAutoParticipantIndex>";
  xml += "<Peers>";
  for (const std::string& peer : params.peers) xml += "<Peer address=\"" + peer + "\"/>";
  xml += "</Peers>";
  if (large) {
    // Fewer periodic announcements and a lease that survives a discovery storm (DDS.md).
    xml += "<SPDPInterval>5s</SPDPInterval><LeaseDuration>30s</LeaseDuration>";
  }
  xml += "</Discovery>";
  xml += "<Internal>";
  // Every process takes bursts now: a world_state of 1024 robots is two 62 kB datagrams per
  // reader, and the world gets every agent process's commands as one message each at once.
  // With Linux's default 208 KiB buffer, 1024 robots overflowed it (15k UDP RcvbufErrors in a
  // few runs) and each loss waited for a heartbeat and a NACK (10-20 ms a tick).
  xml += "<SocketReceiveBufferSize max=\"4MiB\"/>";
  // A writer stops sending while its unacknowledged samples pass the high-water mark, which
  // starts at 30 kB: a world_state of 256 robots (25 kB, two kept) then waited for the readers'
  // acks, which come only after the next heartbeat (5-10 ms): 4.7 ms a tick at 256 robots and
  // 22 ms at 1024, with the processes mostly idle. The histories bound what a writer keeps
  // (keep-last 2 per instance), so the mark only has to be above that.
  xml += "<Watermarks><WhcHigh>" + std::to_string(kWriterHighWaterBytes) +
         "B</WhcHigh><WhcHighInit>" + std::to_string(kWriterHighWaterBytes) +
         "B</WhcHighInit></Watermarks>";
  if (!large) {
    // A lost packet is repaired after the writer's next heartbeat and the reader's NACK delay
    // (100 ms each by default): 1 % loss cut a lockstep run from 2877 to 27 ticks/s and
    // neighbour states came too late; at 10 ms each it ran at 150-171 ticks/s. Capping the
    // heartbeat back-off (Cyclone doubles the interval while a reader stays silent, up to 8 s)
    // at 20 ms took it to 250-275 ticks/s (docs/benchmarks_faults.md).
    xml +=
        "<HeartbeatInterval min=\"5ms\" minsched=\"10ms\" max=\"20ms\">10ms</HeartbeatInterval>"
        "<NackDelay>10ms</NackDelay>";
  } else {
    // Without multicast the built-in writers heartbeat every peer; packets grow like N^2 and a
    // full delivery queue silently drops discovery samples (DDS.md, measured at N = 100).
    xml +=
        "<HeartbeatInterval>2s</HeartbeatInterval>"
        "<DeliveryQueueMaxSamples>4096</DeliveryQueueMaxSamples>"
        "<MultipleReceiveThreads>false</MultipleReceiveThreads>";
  }
  if (params.loss_per_mille > 0) {
    // Cyclone's own fault injection (DDS.md: no netem here): drops that many outgoing packets
    // per thousand, in every process of the run.
    xml += "<Test><XmitLossiness>" + std::to_string(params.loss_per_mille) +
           "</XmitLossiness></Test>";
  }
  xml += "</Internal>";
  if (params.security) xml += SecurityXml(*params.security);
  xml += "</Domain></CycloneDDS>";
  return xml;
}

std::string WithBatchedWrites(const std::string& base) {
  // Cyclone merges the comma-separated parts of a configuration in order.
  const std::string batch =
      "<CycloneDDS><Domain id=\"any\"><Internal><WriteBatch>true</WriteBatch></Internal>"
      "</Domain></CycloneDDS>";
  return base.empty() ? batch : base + "," + batch;
}

}  // namespace swarm::wire
