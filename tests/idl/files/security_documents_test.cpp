#include "idl/files/security_documents.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace swarm::wire {
namespace {

const ProcessGrant& Find(const std::vector<ProcessGrant>& grants, const std::string& role) {
  const auto it = std::find_if(grants.begin(), grants.end(),
                               [&](const ProcessGrant& g) { return g.role == role; });
  if (it == grants.end()) throw std::out_of_range(role);
  return *it;
}

// The partitions in which `grant` may publish `topic` (empty list = the default partition);
// nullopt-like sentinel "none" if it may not publish it at all.
std::vector<std::vector<std::string>> PublishPartitions(const ProcessGrant& g,
                                                        const std::string& topic) {
  std::vector<std::vector<std::string>> out;
  for (const TopicGrant& t : g.publish) {
    if (std::find(t.topics.begin(), t.topics.end(), topic) != t.topics.end()) {
      out.push_back(t.partitions);
    }
  }
  return out;
}

TEST(SecurityDocuments, EachRoleWritesOnlyItsOwnTopics) {
  const std::vector<ProcessGrant> grants = RunGrants(3, true);
  ASSERT_EQ(grants.size(), 6u);  // orchestrator, world, 3 agents, learner
  using Partitions = std::vector<std::vector<std::string>>;
  const ProcessGrant& agent2 = Find(grants, "agent_2");
  EXPECT_EQ(PublishPartitions(agent2, "swarm/command"), Partitions{{"swarm.robot.2"}});
  EXPECT_EQ(PublishPartitions(agent2, "swarm/agent_state"), Partitions{{"swarm.robot.2"}});
  EXPECT_EQ(PublishPartitions(agent2, "swarm/experience"), Partitions{{}});
  EXPECT_TRUE(PublishPartitions(agent2, "swarm/world_state").empty());
  EXPECT_TRUE(PublishPartitions(agent2, "swarm/run_control").empty());
  EXPECT_TRUE(PublishPartitions(agent2, "swarm/policy").empty());
  const ProcessGrant& world = Find(grants, "world");
  // The whole snapshot in the default partition, the shards in theirs
  // (core/formation/world_shard.hpp).
  EXPECT_EQ(PublishPartitions(world, "swarm/world_state"), (Partitions{{}, {"swarm.world.*"}}));
  EXPECT_TRUE(PublishPartitions(world, "swarm/command").empty());
  EXPECT_EQ(PublishPartitions(Find(grants, "orchestrator"), "swarm/run_control"),
            Partitions{{}});
  // The monitor reads the world's progress view (in a partition the world's shard pattern
  // covers, so the world may write it) and, for the live view, the whole snapshot.
  const ProcessGrant& orchestrator = Find(grants, "orchestrator");
  Partitions monitor_reads;
  for (const TopicGrant& t : orchestrator.subscribe) {
    if (std::find(t.topics.begin(), t.topics.end(), "swarm/world_state") != t.topics.end()) {
      monitor_reads.push_back(t.partitions);
    }
  }
  EXPECT_EQ(monitor_reads, (Partitions{{}, {"swarm.world.progress"}}));
  EXPECT_EQ(std::string("swarm.world.progress").rfind("swarm.world.", 0), 0u);
  EXPECT_EQ(PublishPartitions(Find(grants, "learner"), "swarm/policy"), Partitions{{}});
  for (const ProcessGrant& g : grants) {
    EXPECT_EQ(g.subject, "O=bnl-swarm,CN=" + g.role);
    EXPECT_EQ(SubjectForOpenSsl(g.role), "/O=bnl-swarm/CN=" + g.role);
  }
  EXPECT_THROW(Find(RunGrants(3, false), "learner"), std::out_of_range);
}

TEST(SecurityDocuments, PermissionsNameTheDomainTheWindowAndDenyTheRest) {
  const std::string x = PermissionsXml(RunGrants(1, false), 42,
                                       {.not_before_unix_s = 0, .not_after_unix_s = 86400});
  EXPECT_NE(x.find("<not_before>1970-01-01T00:00:00</not_before>"), std::string::npos);
  EXPECT_NE(x.find("<not_after>1970-01-02T00:00:00</not_after>"), std::string::npos);
  EXPECT_NE(x.find("<subject_name>O=bnl-swarm,CN=agent_0</subject_name>"), std::string::npos);
  EXPECT_NE(x.find("<publish><topics><topic>swarm/command</topic><topic>swarm/agent_state"
                   "</topic></topics><partitions><partition>swarm.robot.0</partition>"),
            std::string::npos);
  std::size_t grants = 0;
  std::size_t denies = 0;
  for (std::size_t at = 0; (at = x.find("<grant ", at)) != std::string::npos; ++at) ++grants;
  for (std::size_t at = 0; (at = x.find("<default>DENY</default>", at)) != std::string::npos;
       ++at) {
    ++denies;
  }
  EXPECT_EQ(grants, 3u);
  EXPECT_EQ(denies, 3u);
  std::size_t domains = 0;
  for (std::size_t at = 0; (at = x.find("<id>42</id>", at)) != std::string::npos; ++at) ++domains;
  EXPECT_EQ(domains, 3u);
  EXPECT_THROW(PermissionsXml(RunGrants(1, false), 42, {100, 100}), std::invalid_argument);
}

TEST(SecurityDocuments, GovernanceKeepsStrangersOutAndEncrypts) {
  const std::string x = GovernanceXml(7);
  EXPECT_NE(x.find("<id>7</id>"), std::string::npos);
  EXPECT_NE(x.find("<allow_unauthenticated_participants>false<"), std::string::npos);
  EXPECT_NE(x.find("<enable_join_access_control>true<"), std::string::npos);
  for (const char* kind : {"discovery_protection_kind", "liveliness_protection_kind",
                           "metadata_protection_kind", "data_protection_kind"}) {
    EXPECT_NE(x.find(std::string("<") + kind + ">ENCRYPT<"), std::string::npos) << kind;
  }
  EXPECT_NE(x.find("<enable_read_access_control>true<"), std::string::npos);
  EXPECT_NE(x.find("<enable_write_access_control>true<"), std::string::npos);
}

}  // namespace
}  // namespace swarm::wire
