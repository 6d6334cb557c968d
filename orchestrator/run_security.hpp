#pragma once
/// The DDS Security credentials of one run (`security: {enabled: true}` or `--secure`), made
/// with the `openssl` command of Debian before any process of the run starts.
///
/// Layout of `<run>/security/` (folder 0700, every file 0600):
///   ca_cert.pem                     the run's CA: identity CA and permissions CA (P-256)
///   <role>/cert.pem, <role>/key.pem one identity per process: orchestrator, world, each agent
///                                   process (agent_<i>, or agents_<first>-<last> with several
///                                   robots: launch_plan.hpp), learner (subject
///                                   idl/files/security_documents.hpp)
///   governance.xml/.p7s             what is protected, and its S/MIME signature by the CA
///   permissions.xml/.p7s            who may write and read what (one grant per role), signed
///   observer/cert.pem, key.pem      the read-only observer identity (ObserverGrant) that
///                                   `swarm echo --secure` joins with
/// The CA's private key is deleted once everything is signed: nobody, the run included, can mint
/// another identity or permission for the run afterwards. A restarted process reuses its role's
/// identity.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/config/run_config.hpp"
#include "idl/files/security_documents.hpp"

namespace swarm::orchestrator {

/// The grants of the run's processes (wire::RunGrants), with one grant per agent process
/// (AgentProcesses()) instead of one per robot: a process of several robots may write command
/// and agent_state in the partitions of its own robots, and no other. With one robot per
/// process these are wire::RunGrants' grants.
std::vector<wire::ProcessGrant> RunProcessGrants(const core::config::RunConfig& config);

/// The role of the read-only observer identity a secure run issues for `swarm topics` and
/// `swarm echo --secure` (orchestrator/topic_echo.hpp); its files are under security/observer/.
inline constexpr const char* kObserverRole = "observer";

/// The observer's grant: it reads every topic of the run, in every robot's partition and the
/// default one, and writes none.
wire::ProcessGrant ObserverGrant();

class RunCredentials {
 public:
  /// Makes the CA, one identity per grant and the signed documents in `dir` (created; must not
  /// hold credentials yet), for DDS domain `domain_id`. openssl's output goes to `openssl_log`.
  /// Throws std::runtime_error naming the openssl step that failed and the log.
  RunCredentials(const std::filesystem::path& dir, int domain_id,
                 const std::vector<wire::ProcessGrant>& grants,
                 const std::filesystem::path& openssl_log);

  /// The files the process of `role` configures Cyclone with. Throws std::out_of_range for a
  /// role that has no identity in this run.
  wire::SecurityFiles For(const std::string& role) const;
  const std::filesystem::path& Dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::map<std::string, wire::SecurityFiles> files_;
};

}  // namespace swarm::orchestrator
