#pragma once
/// The DDS Security documents of a run (OMG DDS Security 1.1, builtin plugins), as text to be
/// signed: the governance (what is protected) and the permissions (who may write and read what).
///
/// Governance: no unauthenticated participant, join access control on; discovery, liveliness,
/// submessages (metadata) and payloads are encrypted and authenticated (AES-GCM); RTPS message
/// headers are left plain (every submessage in them is already protected).
///
/// Permissions, one grant per process of the run (default DENY):
///   orchestrator  writes swarm/run_control;              reads swarm/world_state (default
///                 partition and the progress partition swarm.world.progress)
///   world         writes swarm/world_state (default partition and every shard partition
///                 swarm.world.*); reads swarm/command (every robot's partition), run_control
///   agent_<i>     writes swarm/command and swarm/agent_state in partition swarm.robot.<i> only,
///                 and swarm/experience; reads swarm/world_state (default partition and the
///                 shard partition swarm.world.<i>, core/formation/world_shard.hpp),
///                 swarm/run_control, swarm/policy and swarm/agent_state (every robot's partition)
///   learner       writes swarm/policy;                   reads swarm/experience, run_control
/// So an agent's identity cannot command another robot (DDS.md: a rule without partitions
/// allows only the default partition, which is why the per-robot topics name theirs). A
/// process's one swarm/command batch per tick is written in all its robots' partitions; one that
/// names a robot of another process is refused by the world whatever the partition
/// (idl/provenance.hpp, TrustedCommandWriters).
/// RunGrants makes these per-robot grants; a process hosting several robots
/// (deployment.robots_per_process > 1) gets the union of its robots' agent_<i> grants under its
/// own subject (orchestrator/run_security.hpp, RunProcessGrants).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace swarm::wire {

/// One process's DDS Security files (orchestrator/run_security.hpp makes them): PEM
/// certificates and key, and the S/MIME-signed governance and permissions documents.
struct SecurityFiles {
  std::filesystem::path identity_ca;
  std::filesystem::path identity_certificate;
  std::filesystem::path private_key;
  std::filesystem::path permissions_ca;
  std::filesystem::path governance;
  std::filesystem::path permissions;
};

/// One publish or subscribe rule: these topics, in these partitions (empty = default only).
struct TopicGrant {
  std::vector<std::string> topics;
  std::vector<std::string> partitions;
};

/// What one process may do, under the certificate subject `subject` (e.g.
/// "O=bnl-swarm,CN=world": the subject as written in the permissions document).
struct ProcessGrant {
  std::string role;  ///< "orchestrator", "world", "agent_<i>", "learner": the process names
  std::string subject;
  std::vector<TopicGrant> publish;
  std::vector<TopicGrant> subscribe;
};

/// The certificate subject of `role`, as OpenSSL's -subj wants it ("/O=bnl-swarm/CN=<role>"),
/// and as a permissions grant names it ("O=bnl-swarm,CN=<role>").
std::string SubjectForOpenSsl(const std::string& role);
std::string SubjectInPermissions(const std::string& role);

/// The grants of a run with `robots` agents (and a learner if `learner`), in the table above.
std::vector<ProcessGrant> RunGrants(int robots, bool learner);

/// Validity window of the permissions, UTC seconds since the epoch.
struct Validity {
  std::int64_t not_before_unix_s{0};
  std::int64_t not_after_unix_s{0};
};

/// The governance document for `domain_id`.
std::string GovernanceXml(int domain_id);
/// The permissions document: every grant, on `domain_id`, valid in `validity`.
std::string PermissionsXml(const std::vector<ProcessGrant>& grants, int domain_id,
                           const Validity& validity);

}  // namespace swarm::wire
