#include "idl/files/security_documents.hpp"

#include <ctime>
#include <stdexcept>

#include "idl/topic_names.hpp"

namespace swarm::wire {

namespace {

constexpr const char* kOrganisation = "bnl-swarm";

// xsd:dateTime in UTC, e.g. 2026-12-17T10:00:00.
std::string DateTime(std::int64_t unix_s) {
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  if (gmtime_r(&t, &tm) == nullptr) throw std::invalid_argument("PermissionsXml: bad time");
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string Domains(int domain_id) {
  return "<domains><id>" + std::to_string(domain_id) + "</id></domains>";
}

void AppendRule(const char* element, const TopicGrant& grant, std::string* out) {
  *out += std::string("<") + element + "><topics>";
  for (const std::string& t : grant.topics) *out += "<topic>" + t + "</topic>";
  *out += "</topics>";
  if (!grant.partitions.empty()) {
    *out += "<partitions>";
    for (const std::string& p : grant.partitions) *out += "<partition>" + p + "</partition>";
    *out += "</partitions>";
  }
  *out += std::string("</") + element + ">";
}

ProcessGrant Grant(const std::string& role) {
  ProcessGrant g;
  g.role = role;
  g.subject = SubjectInPermissions(role);
  return g;
}

}  // namespace

std::string SubjectInPermissions(const std::string& role) {
  return std::string("O=") + kOrganisation + ",CN=" + role;
}

std::string SubjectForOpenSsl(const std::string& role) {
  return std::string("/O=") + kOrganisation + "/CN=" + role;
}

std::vector<ProcessGrant> RunGrants(int robots, bool learner) {
  std::vector<ProcessGrant> grants;
  ProcessGrant orchestrator = Grant("orchestrator");
  orchestrator.publish = {{{kRunControlTopic}, {}}};
  orchestrator.subscribe = {{{kWorldStateTopic}, {}}, {{kWorldStateTopic}, {kWorldProgressPartition}}};
  grants.push_back(orchestrator);

  ProcessGrant world = Grant("world");
  world.publish = {{{kWorldStateTopic}, {}}, {{kWorldStateTopic}, {kAnyWorldShardPartition}}};
  world.subscribe = {{{kCommandTopic}, {kAnyRobotPartition}}, {{kRunControlTopic}, {}}};
  grants.push_back(world);

  for (int id = 0; id < robots; ++id) {
    ProcessGrant agent = Grant("agent_" + std::to_string(id));
    agent.publish = {{{kCommandTopic, kAgentStateTopic}, {RobotPartition(id)}},
                     {{kExperienceTopic}, {}}};
    agent.subscribe = {{{kWorldStateTopic, kRunControlTopic, kPolicyTopic}, {}},
                       {{kAgentStateTopic}, {kAnyRobotPartition}},
                       {{kWorldStateTopic}, {WorldShardPartition(id)}}};
    grants.push_back(agent);
  }
  if (learner) {
    ProcessGrant l = Grant("learner");
    l.publish = {{{kPolicyTopic}, {}}};
    l.subscribe = {{{kExperienceTopic, kRunControlTopic, kWorldStateTopic}, {}}};
    grants.push_back(l);
  }
  return grants;
}

std::string GovernanceXml(int domain_id) {
  std::string x =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
      "xsi:noNamespaceSchemaLocation="
      "\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
      "<domain_access_rules><domain_rule>";
  x += Domains(domain_id);
  x +=
      "<allow_unauthenticated_participants>false</allow_unauthenticated_participants>"
      "<enable_join_access_control>true</enable_join_access_control>"
      "<discovery_protection_kind>ENCRYPT</discovery_protection_kind>"
      "<liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>"
      "<rtps_protection_kind>NONE</rtps_protection_kind>"
      "<topic_access_rules><topic_rule><topic_expression>*</topic_expression>"
      "<enable_discovery_protection>true</enable_discovery_protection>"
      "<enable_liveliness_protection>true</enable_liveliness_protection>"
      "<enable_read_access_control>true</enable_read_access_control>"
      "<enable_write_access_control>true</enable_write_access_control>"
      "<metadata_protection_kind>ENCRYPT</metadata_protection_kind>"
      "<data_protection_kind>ENCRYPT</data_protection_kind>"
      "</topic_rule></topic_access_rules>"
      "</domain_rule></domain_access_rules>\n</dds>\n";
  return x;
}

std::string PermissionsXml(const std::vector<ProcessGrant>& grants, int domain_id,
                           const Validity& validity) {
  if (validity.not_after_unix_s <= validity.not_before_unix_s) {
    throw std::invalid_argument("PermissionsXml: the validity window is empty");
  }
  std::string x =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
      "xsi:noNamespaceSchemaLocation="
      "\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
      "<permissions>\n";
  for (const ProcessGrant& g : grants) {
    x += "<grant name=\"" + g.role + "\"><subject_name>" + g.subject + "</subject_name>";
    x += "<validity><not_before>" + DateTime(validity.not_before_unix_s) +
         "</not_before><not_after>" + DateTime(validity.not_after_unix_s) +
         "</not_after></validity>";
    x += "<allow_rule>" + Domains(domain_id);
    for (const TopicGrant& t : g.publish) AppendRule("publish", t, &x);
    for (const TopicGrant& t : g.subscribe) AppendRule("subscribe", t, &x);
    x += "</allow_rule><default>DENY</default></grant>\n";
  }
  x += "</permissions>\n</dds>\n";
  return x;
}

}  // namespace swarm::wire
