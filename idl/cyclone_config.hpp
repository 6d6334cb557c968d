#pragma once
/// The per-run Cyclone DDS configuration (DDS.md): loopback 127.0.0.1 only, no multicast,
/// unicast discovery through Peer 127.0.0.1 (a run on several hosts, `hosts:`: the process's
/// host address instead of loopback, and every host's address as a peer), automatic participant index with
/// MaxAutoParticipantIndex sized to the run, and for large runs the discovery / heartbeat /
/// buffer settings DDS.md measured (SPDP 5 s, lease 30 s, heartbeat 2 s, delivery queue 4096,
/// one receive thread). Every run asks for a 4 MiB socket receive buffer and lets a writer keep
/// 4 MiB unacknowledged (kWriterHighWaterBytes), and on loopback uses 64 KiB messages
/// (kLoopbackMessageBytes).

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

/// On loopback (interface 127.x): the UDP payload Cyclone may build (General/MaxMessageSize,
/// below the 65507-byte UDP limit) and the fragment a large sample is cut into
/// (General/FragmentSize, leaving room for the RTPS headers). Bytes.
inline constexpr int kLoopbackMessageBytes = 65000;
inline constexpr int kLoopbackFragmentBytes = 62000;

/// The unacknowledged bytes at which a writer stops sending (Internal/Watermarks/WhcHigh and
/// WhcHighInit, 500 kB and 30 kB by default), every run.
inline constexpr int kWriterHighWaterBytes = 4 << 20;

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

/// `base` (a CYCLONEDDS_URI value: XML or file URIs, may be empty) with Internal/WriteBatch on:
/// a write then waits in its writer's message until Writer::Flush (idl/entities.hpp) or the
/// message is full, so a burst of samples of one writer leaves as one UDP message instead of one
/// each. For a process whose loop flushes every writer before it blocks
/// (robot_agent/agent_host_node.hpp); Cyclone 0.10 batches every writer of the process or none.
std::string WithBatchedWrites(const std::string& base);

/// The XML for CYCLONEDDS_URI (domain id "any": the domain id is passed to the participant).
/// Throws std::invalid_argument if participants is outside [1, kMaxParticipantsPerDomain] or the
/// interface address or the peers are missing, and
/// std::runtime_error if security is asked for but the plugins were not found.
std::string MakeCycloneConfig(const CycloneConfigParams& params);

}  // namespace swarm::wire
