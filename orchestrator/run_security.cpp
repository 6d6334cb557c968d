#include "orchestrator/run_security.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <stdexcept>

#include "idl/files/file_write.hpp"
#include "idl/topic_names.hpp"
#include "orchestrator/launch_plan.hpp"

extern char** environ;

namespace swarm::orchestrator {

namespace fs = std::filesystem;

namespace {

// How long the certificates and permissions are valid: long enough for the longest run the
// config limits allow to be resumed, short enough that stolen credentials expire.
constexpr int kValidDays = 30;
constexpr const char* kCurve = "ec_paramgen_curve:prime256v1";

// Runs `openssl args...` with stdout and stderr appended to `log`; throws naming `step`.
void OpenSsl(const std::vector<std::string>& args, const fs::path& log, const std::string& step) {
  std::vector<std::string> words = {"openssl"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "openssl", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    throw std::runtime_error("DDS Security: cannot start openssl (Debian package openssl) for " +
                             step);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("DDS Security: waitpid(openssl) failed");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("DDS Security: openssl failed to " + step + "; see " +
                             log.string());
  }
}

void WriteText(const fs::path& path, const std::string& text) {
  runfiles::WriteFileAtomically(path, text);  // a WriteError names the file and the reason
}

// Owner-only access for the folder tree and its files (keys and all).
void RestrictToOwner(const fs::path& dir) {
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace);
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    fs::permissions(e.path(),
                    e.is_directory() ? fs::perms::owner_all
                                     : fs::perms::owner_read | fs::perms::owner_write,
                    fs::perm_options::replace);
  }
}

// Adds `more`'s partitions to `into`, rule by rule (both grants come from one template, so
// their rules line up), keeping each partition once.
void MergeRules(const std::vector<wire::TopicGrant>& more, std::vector<wire::TopicGrant>* into) {
  for (std::size_t i = 0; i < more.size() && i < into->size(); ++i) {
    std::vector<std::string>& partitions = (*into)[i].partitions;
    for (const std::string& p : more[i].partitions) {
      if (std::find(partitions.begin(), partitions.end(), p) == partitions.end()) {
        partitions.push_back(p);
      }
    }
  }
}

}  // namespace

std::vector<wire::ProcessGrant> RunProcessGrants(const core::config::RunConfig& config) {
  const std::vector<wire::ProcessGrant> per_robot = wire::RunGrants(
      core::config::RobotCount(config.scenario), core::config::IsLearned(config.run.policy));
  std::map<std::string, const wire::ProcessGrant*> by_role;
  for (const wire::ProcessGrant& g : per_robot) by_role[g.role] = &g;
  std::vector<wire::ProcessGrant> out;
  for (const wire::ProcessGrant& g : per_robot) {
    if (g.role.rfind("agent_", 0) != 0) out.push_back(g);
    if (g.role != "world") continue;
    // The agent processes, where the agents were (after the world).
    for (const AgentProcess& host : AgentProcesses(config)) {
      wire::ProcessGrant merged = *by_role.at("agent_" + std::to_string(host.first_robot));
      merged.role = host.name;
      merged.subject = wire::SubjectInPermissions(host.name);
      for (int id = host.first_robot + 1; id < host.first_robot + host.robot_count; ++id) {
        const wire::ProcessGrant& robot = *by_role.at("agent_" + std::to_string(id));
        MergeRules(robot.publish, &merged.publish);
        MergeRules(robot.subscribe, &merged.subscribe);
      }
      out.push_back(merged);
    }
  }
  return out;
}

wire::ProcessGrant ObserverGrant() {
  wire::ProcessGrant g;
  g.role = kObserverRole;
  g.subject = wire::SubjectInPermissions(kObserverRole);
  g.subscribe = {{{wire::kWorldStateTopic, wire::kRunControlTopic, wire::kExperienceTopic,
                   wire::kPolicyTopic},
                  {}},
                 {{wire::kAgentStateTopic, wire::kCommandTopic}, {wire::kAnyRobotPartition}}};
  return g;
}

RunCredentials::RunCredentials(const fs::path& dir, int domain_id,
                               const std::vector<wire::ProcessGrant>& grants,
                               const fs::path& openssl_log)
    : dir_(dir) {
  if (fs::exists(dir / "ca_cert.pem")) {
    throw std::runtime_error("DDS Security: " + dir.string() + " already holds credentials");
  }
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace);
  // Keys are created owner-only from the first byte (openssl writes them with the umask).
  const mode_t old_umask = umask(077);
  const std::string days = std::to_string(kValidDays);
  const fs::path ca_cert = dir / "ca_cert.pem";
  const fs::path ca_key = dir / "ca_key.pem";
  try {
    OpenSsl({"req", "-x509", "-newkey", "ec", "-pkeyopt", kCurve, "-nodes", "-keyout",
             ca_key.string(), "-out", ca_cert.string(), "-days", days, "-subj",
             "/O=bnl-swarm/CN=bnl-swarm run CA"},
            openssl_log, "make the run's CA");
    int serial = 1;
    for (const wire::ProcessGrant& g : grants) {
      const fs::path role_dir = dir / g.role;
      fs::create_directories(role_dir);
      const fs::path csr = role_dir / "request.csr";
      wire::SecurityFiles f;
      f.identity_ca = ca_cert;
      f.permissions_ca = ca_cert;
      f.identity_certificate = role_dir / "cert.pem";
      f.private_key = role_dir / "key.pem";
      f.governance = dir / "governance.p7s";
      f.permissions = dir / "permissions.p7s";
      OpenSsl({"req", "-newkey", "ec", "-pkeyopt", kCurve, "-nodes", "-keyout",
               f.private_key.string(), "-out", csr.string(), "-subj",
               wire::SubjectForOpenSsl(g.role)},
              openssl_log, "make the key of " + g.role);
      OpenSsl({"x509", "-req", "-in", csr.string(), "-CA", ca_cert.string(), "-CAkey",
               ca_key.string(), "-set_serial", std::to_string(serial++), "-days", days, "-out",
               f.identity_certificate.string()},
              openssl_log, "certify " + g.role);
      fs::remove(csr);
      files_.emplace(g.role, f);
    }
    const auto now = std::chrono::system_clock::now();
    const std::int64_t now_s =
        std::chrono::duration_cast<std::chrono::seconds>(now.time_since_epoch()).count();
    const wire::Validity validity{now_s - 3600, now_s + std::int64_t{kValidDays} * 86400};
    WriteText(dir / "governance.xml", wire::GovernanceXml(domain_id));
    WriteText(dir / "permissions.xml", wire::PermissionsXml(grants, domain_id, validity));
    for (const char* doc : {"governance", "permissions"}) {
      const std::string name(doc);
      OpenSsl({"smime", "-sign", "-text", "-in", (dir / (name + ".xml")).string(), "-out",
               (dir / (name + ".p7s")).string(), "-signer", ca_cert.string(), "-inkey",
               ca_key.string()},
              openssl_log, "sign the " + name);
    }
  } catch (...) {
    umask(old_umask);
    fs::remove(ca_key);
    throw;
  }
  umask(old_umask);
  fs::remove(ca_key);
  RestrictToOwner(dir);
}

wire::SecurityFiles RunCredentials::For(const std::string& role) const {
  const auto it = files_.find(role);
  if (it == files_.end()) {
    throw std::out_of_range("DDS Security: the run has no identity for '" + role + "'");
  }
  return it->second;
}

}  // namespace swarm::orchestrator
