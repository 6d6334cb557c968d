#pragma once
/// The per-run Cyclone DDS configuration (DDS.md): loopback 127.0.0.1 only, no multicast,
/// unicast discovery through Peer 127.0.0.1 (a run on several hosts, `hosts:`: the process's
/// host address instead of loopback, and every host's address as a peer), automatic participant index with
/// MaxAutoParticipantIndex sized to the run, and for large runs the discovery / heartbeat /
/// buffer settings DDS.md measured (SPDP 5 s, lease 30 s, heartbeat 2 s, delivery queue 4096,
/// 4 MiB receive buffer, one receive thread).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "idl/files/security_documents.hpp"

namespace swarm::wire {

/// Unicast discovery on one host stops at participant index 118 (DDS.md): at most 119
/// participants per domain.
inline constexpr int kMaxParticipantsPerDomain = 119;

/// Runs with more participants than this get the large-swarm tuning. Below it the plain
/// loopback rules discover faster (DDS.md: 0.3-0.4 s instead of 1.2 s at 20 participants).
inline constexpr int kLargeRunParticipants = 20;

/// The folder of Cyclone's builtin security plugins (libdds_security_{auth,ac,crypto}.so; in
/// Debian, the libddsc0debian private folder), found when the project was configured; "" if
/// they were not found.
std::filesystem::path SecurityPluginDir();

struct CycloneConfigParams {
  /// Participants expected in the run (world + agents + orchestrator + learner), >= 1 and
  /// <= kMaxParticipantsPerDomain.
  int participants{2};
  /// Participant-index head room for restarted processes whose old index is still leased.
  int index_margin{8};
  /// Outgoing packets every process drops per thousand (Internal/Test/XmitLossiness): a test
  /// and benchmark knob for lossy networks, 0 in normal runs.
  int loss_per_mille{0};
  /// The one address the process sends from and advertises (General/Interfaces/
  /// NetworkInterface) and the unicast discovery peers (Discovery/Peers): loopback for a run on
  /// one host; a run on several hosts gives the host's address and every host's. Not empty.
  std::string interface_address{"127.0.0.1"};
  std::vector<std::string> peers{"127.0.0.1"};
  /// DDS Security for this process (authentication, access control, encryption); none = off.
  std::optional<SecurityFiles> security{};
};

/// The XML for CYCLONEDDS_URI (domain id "any": the domain id is passed to the participant).
/// Throws std::invalid_argument if participants is outside [1, kMaxParticipantsPerDomain] or the
/// interface address or the peers are missing, and
/// std::runtime_error if security is asked for but the plugins were not found.
std::string MakeCycloneConfig(const CycloneConfigParams& params);

}  // namespace swarm::wire
